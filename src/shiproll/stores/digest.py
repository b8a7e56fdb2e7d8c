"""Digests of stored arrays: each tile of a basin map or block of seaway realisations is written with the
SHA-256 of its bytes, and checked against it when the store is opened again."""

from __future__ import annotations

import hashlib

import numpy as np

#: bytes of the SHA-256 kept per tile
DIGEST_BYTES = 16


def tile_digest(k: int, arrays: dict, names) -> np.ndarray:
    """SHA-256 digest (its first 16 bytes) of tile ``k``'s arrays ``names`` (name, dtype, shape and bytes).

    SHA-256 rather than BLAKE2b: processors with the SHA extensions hash about twice as fast.
    """
    h = hashlib.sha256()
    h.update(f"tile {k}".encode())
    for n in names:
        a = np.ascontiguousarray(arrays[n])
        h.update(f"{n} {a.dtype.str} {a.shape}".encode())
        h.update(a.reshape(-1).view(np.uint8))          # the bytes of tobytes(), without the copy
    return np.frombuffer(h.digest()[:DIGEST_BYTES], np.uint8)
