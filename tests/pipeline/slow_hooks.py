"""Hooks used by the tests: one that hangs."""

import time


def hang(value, **kwargs):
    time.sleep(3600)
    return value
