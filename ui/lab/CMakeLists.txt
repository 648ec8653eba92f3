# ui/lab
