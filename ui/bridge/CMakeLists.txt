# ui/bridge
