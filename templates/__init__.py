"""Jinja templates of the generated folder (this file only makes them installable package data)."""
