# tests/ui/lab
