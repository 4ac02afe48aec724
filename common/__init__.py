"""The bottom layer: what every entry point shares (exit codes, the command-line helpers,
atomic file writes). Imports nothing from the project."""
