"""The package version, in a module of its own so any module can import it without importing the API."""

__version__ = "0.4.0"
