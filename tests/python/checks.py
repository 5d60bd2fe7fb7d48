"""What the check scripts share: stop with a message on the first condition that fails."""
import sys


def check(condition, message):
    if not condition:
        print("FAILED:", message)
        sys.exit(1)
