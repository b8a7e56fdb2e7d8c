"""A Zarr store of the realisations of each sea state of a scatter diagram, resumable after a kill.

Layout: per-realisation arrays over ``(hs, tz, realisation[, angle])``, one chunk per sea state (cell);
per cell a BLAKE2b ``cell_digest`` of its arrays (:func:`shiproll.basins.store.tile_digest`) and a
``cell_done`` flag, written after the data. On opening, each cell is checked against its digest: a cell
whose data match is done, any other is computed again. The realisations of a cell are deterministic
(seeded by the cell), so a run killed and resumed ends bit-identical to one never interrupted. The
settings are kept in the group attributes; a store made for other settings is refused. One run at a
time writes a store (:class:`shiproll.stores.lock.StoreLock`).
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np

from .._metadata import attrs
from ..stores.lock import StoreLock
from ..stores.digest import DIGEST_BYTES, tile_digest

#: name -> (dtype, fill, has an angle axis, metadata row)
CELL_ARRAYS = {
    "capsize_time": ("f8", np.nan, False, "capsize_time_exposure"),
    "warmup_capsized": ("i1", -1, False, "warmup_capsized"),
    "peak_roll_angle": ("f8", np.nan, False, "peak_roll_angle"),
    "first_passage_time": ("f8", np.nan, True, "first_passage_time"),
    "upcrossing_count": ("i8", -1, True, "upcrossing_count"),
    "downcrossing_count": ("i8", -1, True, "downcrossing_count"),
}
NAMES = tuple(CELL_ARRAYS)
FORMAT = 1


def _refuse(path, what):
    raise ValueError(f"the seaway store {path} {what}; start again with overwrite=True or choose a new store path")


class CellStore:
    """Per-cell realisation arrays in a Zarr group, with digests and done flags."""

    def __init__(self, path, shape, realisations, n_angles, config: dict, overwrite=False):
        import zarr

        self.path = str(path)
        self.shape = tuple(shape)
        self.R, self.A = int(realisations), int(n_angles)
        self.lock = StoreLock(path, kind="seaway store")
        self.lock.acquire()
        try:
            text = json.dumps(config, sort_keys=True)
            p = Path(self.path)
            fresh = overwrite or not p.exists() or (p.is_dir() and not any(p.iterdir()))
            if not fresh:
                try:
                    root = zarr.open_group(self.path, mode="r")
                    old = root.attrs.get("shiproll_seaway_config")
                except Exception as exc:  # noqa: BLE001 - unreadable metadata
                    _refuse(self.path, f"has no readable group metadata ({type(exc).__name__})")
                if old is None:
                    _refuse(self.path, "holds no shiproll seaway run")
                if old != text:
                    _refuse(self.path, "was made for other settings (sea states, exposure, realisations, seed, ship "
                                       "or angles)")
            if fresh and p.exists():
                shutil.rmtree(p) if p.is_dir() else p.unlink()
            self.root = zarr.open_group(self.path, mode="w" if fresh else "r+")
            if fresh:
                self._create(text)
        except BaseException:
            self.lock.release()
            raise

    def _create(self, text):
        from zarr.codecs import ZstdCodec

        for n, (dtype, fill, ang, row) in CELL_ARRAYS.items():
            shape = self.shape + (self.R,) + ((self.A,) if ang else ())
            chunks = (1, 1, self.R) + ((self.A,) if ang else ())
            dims = ["hs", "tz", "realisation"] + (["angle"] if ang else [])
            arr = self.root.create_array(n, shape=shape, chunks=chunks, dtype=dtype, fill_value=fill,
                                         dimension_names=dims, compressors=ZstdCodec(level=1))
            arr.attrs.update(attrs(row))
        done = self.root.create_array("cell_done", shape=self.shape, chunks=(1, 1), dtype="i1", fill_value=0,
                                      dimension_names=["hs", "tz"])
        done.attrs.update({"long_name": "sea state finished and written, 1 yes 0 no", "units": "1"})
        dig = self.root.create_array("cell_digest", shape=self.shape + (DIGEST_BYTES,), chunks=(1, 1, DIGEST_BYTES),
                                     dtype="u1", fill_value=0, dimension_names=["hs", "tz", "digest_byte"])
        dig.attrs.update({"long_name": "BLAKE2b digest of the sea state's realisation arrays", "units": "1"})
        self.root.attrs.update({"shiproll_seaway_config": text, "shiproll_seaway_store_format": FORMAT})

    def read(self, k) -> dict:
        i, j = divmod(k, self.shape[1])
        return {n: np.asarray(self.root[n][i, j]) for n in NAMES}

    def cell_ok(self, k) -> bool:
        """Whether cell ``k`` is done and its arrays match their digest."""
        i, j = divmod(k, self.shape[1])
        try:
            stored = np.asarray(self.root["cell_digest"][i, j], np.uint8)
            if not stored.any() or int(self.root["cell_done"][i, j]) != 1:
                return False
            return np.array_equal(tile_digest(k, self.read(k), NAMES), stored)
        except Exception:  # noqa: BLE001 - an unreadable chunk is a cell to compute again
            return False

    def write(self, k, arrays):
        """Data first, then the digest, then the done flag (a kill in between leaves the cell to redo)."""
        i, j = divmod(k, self.shape[1])
        arrays = {n: np.asarray(arrays[n], dtype=CELL_ARRAYS[n][0]) for n in NAMES}
        self.root["cell_done"][i, j] = 0
        for n in NAMES:
            self.root[n][i, j] = arrays[n]
        self.root["cell_digest"][i, j] = tile_digest(k, arrays, NAMES)
        self.root["cell_done"][i, j] = 1

    def close(self):
        self.lock.release()
