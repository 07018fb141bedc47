"""URDF robots (placeholder; the lead replaces this file with the package's front door)."""

__all__: list[str] = []
