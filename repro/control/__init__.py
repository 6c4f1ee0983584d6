"""Controllers: one protocol for PID, SAC-MLP and RSAC, so every experiment treats them alike."""

from repro.control.base import Controller, SafeController

__all__ = ["Controller", "SafeController"]
