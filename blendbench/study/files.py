"""Writing study files so that a reader (or a resumed session) never sees half of one."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from blendbench.files import atomic_write
from blendbench.errors import BlendbenchError


def write_json_atomic(path: Path, data: Any) -> None:
    """Create or replace `path` with `data` as JSON, all or nothing."""
    atomic_write(path, lambda f: json.dump(data, f, indent=2), mode="w")


def read_json(path: Path, what: str) -> Any:
    """The JSON at `path`; `what` names the file in the one-line error if it is missing or broken."""
    try:
        with open(path) as f:
            return json.load(f)
    except FileNotFoundError:
        raise BlendbenchError(f"{what} {path} not found") from None
    except IsADirectoryError:
        raise BlendbenchError(f"{what} {path} is a folder: expected a JSON file") from None
    except UnicodeDecodeError:
        raise BlendbenchError(f"{what} {path} is binary, not JSON text") from None
    except json.JSONDecodeError as err:
        raise BlendbenchError(f"{what} {path} is not valid JSON ({err})") from None
    except OSError as err:
        raise BlendbenchError(f"{what} {path} cannot be read ({err.strerror or type(err).__name__})") from None
