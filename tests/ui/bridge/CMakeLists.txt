# tests/ui/bridge
