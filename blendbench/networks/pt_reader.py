"""A `.pt` state_dict read into numpy arrays without importing torch (about 2 s of a run's start-up).

`torch.save` writes a zip: `<root>/data.pkl`, a pickle of the dict whose tensors
are `torch._utils._rebuild_tensor_v2(storage, offset, size, stride, ...)`
calls, each storage a persistent id `("storage", torch.<Type>Storage, key,
location, numel)` whose bytes are the entry `<root>/data/<key>` (little-endian,
as `<root>/byteorder` says). This reader unpickles only those names (and
`collections.OrderedDict`), as `torch.load(weights_only=True)` allows no more,
and builds each tensor as a read-only numpy view of its storage's bytes. Anything
else is a `ValueError`, which the checkpoint loader turns into its one line.
`tests/test_copilot.py` holds it equal to `torch.load` on every shipped checkpoint.
"""

from __future__ import annotations

import collections
import io
import os
import pickle
import zipfile

import numpy as np

DTYPES = {  # torch's storage types (their names in the pickle) and the numpy dtypes of their bytes
    "FloatStorage": np.float32,
    "DoubleStorage": np.float64,
    "HalfStorage": np.float16,
    "LongStorage": np.int64,
    "IntStorage": np.int32,
    "ShortStorage": np.int16,
    "CharStorage": np.int8,
    "ByteStorage": np.uint8,
    "BoolStorage": np.bool_,
}


class _Storage:
    """A storage type of the pickle: what dtype its bytes are."""

    def __init__(self, name: str):
        self.dtype = np.dtype(DTYPES[name])


def _rebuild_tensor(storage: np.ndarray, offset: int, size, stride, *_ignored) -> np.ndarray:
    """`torch._utils._rebuild_tensor_v2` in numpy: the view of `storage` a tensor of `size` and `stride` is."""
    size, stride = tuple(size), tuple(stride)
    if len(size) != len(stride) or min((*size, *stride, offset), default=0) < 0:
        raise ValueError(f"a tensor of size {size} and stride {stride}")
    extent = offset + sum((n - 1) * step for n, step in zip(size, stride)) + 1 if all(size) else 0
    if extent > len(storage):  # as_strided does not check: a view past the storage's end would read other memory
        raise ValueError(f"a tensor of size {size} past its storage's {len(storage)} values")
    itemsize = storage.dtype.itemsize
    return np.lib.stride_tricks.as_strided(storage[offset:], size, tuple(step * itemsize for step in stride), writeable=False)


class _Unpickler(pickle.Unpickler):
    def __init__(self, archive: zipfile.ZipFile, root: str, data: bytes):
        super().__init__(io.BytesIO(data))
        self.archive, self.root = archive, root

    def find_class(self, module: str, name: str):
        if (module, name) == ("collections", "OrderedDict"):
            return collections.OrderedDict
        if (module, name) == ("torch._utils", "_rebuild_tensor_v2"):
            return _rebuild_tensor
        if module == "torch" and name in DTYPES:
            return _Storage(name)
        raise ValueError(f"a checkpoint holds no {module}.{name}")

    def persistent_load(self, pid):
        kind, storage, key, _location, numel = pid
        if kind != "storage" or not isinstance(storage, _Storage):
            raise ValueError(f"unknown persistent id {kind!r}")
        raw = self.archive.read(f"{self.root}/data/{key}")
        return np.frombuffer(raw, dtype=storage.dtype.newbyteorder("<"), count=numel)


def read_state_dict(path: str | os.PathLike) -> dict:
    """The dict `torch.save` wrote at `path`, its tensors as numpy arrays (read-only views); a ValueError if it is not one."""
    try:
        with zipfile.ZipFile(path) as archive:
            [pickled] = [name for name in archive.namelist() if name.endswith("/data.pkl")]
            root = pickled.rsplit("/", 1)[0]
            if f"{root}/byteorder" in archive.namelist() and archive.read(f"{root}/byteorder") != b"little":
                raise ValueError("big-endian storages")
            return _Unpickler(archive, root, archive.read(pickled)).load()
    except (zipfile.BadZipFile, pickle.UnpicklingError, KeyError, TypeError, EOFError) as err:
        raise ValueError(str(err)) from None
