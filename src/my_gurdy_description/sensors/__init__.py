"""Sensor models (clean value first, noise applied separately)."""
