# ui/widgets
