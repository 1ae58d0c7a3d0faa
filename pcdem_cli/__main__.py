"""``python -m pcdem_cli`` is the same as the ``pcdem`` command."""

from .cli import main

if __name__ == "__main__":  # a spawned worker imports this module too
    main()
