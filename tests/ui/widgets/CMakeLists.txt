# tests/ui/widgets
