# ui/io
