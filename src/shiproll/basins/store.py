"""Zarr stores of basin maps that describe themselves, check themselves and resume.

Layout (``shiproll_store_format`` 3): one chunk per tile for every per-cell array; per tile a
``tile_digest`` (SHA-256, first 16 bytes, of the tile's per-cell results and its number) and a
``tile_done`` flag, each its own chunk so that writing one tile never rewrites another's; after the
merge a ``final_digest`` per tile over ``label`` and ``reference_safe``; digests of the seeds'
attractor table and of the final attractor table in the group attributes. Fill values are no legal
code (``status`` and ``label`` fill with -128), so a missing chunk can never pass for a result. One
run at a time writes a store (:mod:`.lock`).

On opening, every tile is checked against its digest: a tile whose data match is done (a lost or
truncated ``tile_done`` flag is rewritten), a tile whose chunks are missing, truncated or changed is
reported and computed again (the computation is deterministic, so the map comes out bit-identical).
Lost array metadata cannot be checked and is refused with the fix. A finished store whose digests
all match is returned as it is, without computing anything.
"""

from __future__ import annotations

import hashlib
import json
import shutil
import warnings
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .._validation import ShiprollWarning
from .._metadata import attrs
from ..stores.digest import DIGEST_BYTES, tile_digest  # noqa: F401  (re-exported for the seaway)
from ..stores.lock import StoreLock
from .tiles import CELL_VARS, DIMS, FINAL_VARS, TAIL, TAIL_VARS

FORMAT = 3
CELL_NAMES = tuple(CELL_VARS) + TAIL_VARS
FINAL_NAMES = tuple(FINAL_VARS)
_PER_TILE = ("tile_done", "tile_digest", "final_digest")
_FIXED = ("initial_angle", "initial_velocity", "tail", "tile_done", "tile_digest", "final_digest")


def set_attrs(node, values: dict):
    """Add ``values`` to the attributes of a zarr array or group in one metadata write
    (``attrs.update`` rewrites the metadata once per key)."""
    update = getattr(node, "update_attributes", None)
    if update is None:  # pragma: no cover - a zarr without it
        node.attrs.update(values)
    else:
        update(dict(values))


def _chunk_encoder(metadata):
    """See :meth:`ZarrSink._encoder`."""
    try:
        from zarr.codecs import BloscCodec, BytesCodec
    except ImportError:  # pragma: no cover - another zarr layout
        return None
    codecs = tuple(getattr(metadata, "codecs", ()))
    if not codecs or not isinstance(codecs[0], BytesCodec):
        return None
    little = lambda v: v.astype(v.dtype.newbyteorder("<"), copy=False)  # noqa: E731 - the v3 "bytes" codec
    if len(codecs) == 1:
        return lambda v: little(v).tobytes()
    if len(codecs) == 2 and isinstance(codecs[1], BloscCodec):
        import numcodecs

        c = codecs[1]
        shuffle = {"noshuffle": numcodecs.Blosc.NOSHUFFLE, "shuffle": numcodecs.Blosc.SHUFFLE,
                   "bitshuffle": numcodecs.Blosc.BITSHUFFLE}[str(getattr(c.shuffle, "value", c.shuffle))]
        blosc = numcodecs.Blosc(cname=str(getattr(c.cname, "value", c.cname)), clevel=int(c.clevel), shuffle=shuffle,
                                blocksize=int(c.blocksize or 0))
        return lambda v: bytes(blosc.encode(little(v)))
    return None


def _short(exc: Exception) -> str:
    text = str(exc).strip().splitlines()[0] if str(exc).strip() else ""
    return f"{type(exc).__name__}: {text[:120]}" if text else type(exc).__name__


def _refuse_metadata(path, what):
    raise ValueError(f"the basin store {path} {what}; its tiles cannot be checked, so start again with "
                     "overwrite=True (--overwrite) or choose a new store path")


@dataclass
class Report:
    """What a check of a store found: ``ok`` tiles, ``todo`` (never finished), ``damaged`` {tile: reason}."""

    path: str
    n_tiles: int
    ok: list = field(default_factory=list)
    todo: list = field(default_factory=list)
    damaged: dict = field(default_factory=dict)
    repaired_flags: list = field(default_factory=list)
    finished: bool = False
    final_damaged: dict = field(default_factory=dict)

    @property
    def intact(self) -> bool:
        return not self.damaged and not self.final_damaged

    def lines(self, grid=None):
        """One sentence per problem, naming the tile (and its rows and columns) and the fix."""
        out = []
        for k, why in sorted({**self.final_damaged, **self.damaged}.items()):
            where = ""
            if grid is not None:
                r, c = grid.tile_slices(k)
                where = f" (velocity rows {r.start}:{r.stop}, angle columns {c.start}:{c.stop})"
            out.append(f"tile {k}{where} of {self.path}: {why}; rerun the same command to compute it again")
        return out


class ZarrSink:
    """Finished tiles written to a Zarr store (one chunk per tile) with a digest and a done flag per tile."""

    def __init__(self, grid, path, config: dict, overwrite=False):
        import zarr

        self.grid = grid
        self.path = str(path)
        self.lock = StoreLock(path)
        self.lock.acquire()
        try:
            text = json.dumps(config, sort_keys=True)
            self.fresh = overwrite or _is_new(Path(self.path))
            if not self.fresh:
                _check_config(self.path, text)
            if self.fresh and Path(self.path).exists():
                shutil.rmtree(self.path) if Path(self.path).is_dir() else Path(self.path).unlink()
            self.root = zarr.open_group(self.path, mode="w" if self.fresh else "r+")
            if self.fresh:
                self._create(text)
            else:
                self._check_arrays()
            self.report = (Report(self.path, grid.n_tiles, todo=list(range(grid.n_tiles))) if self.fresh
                           else self.check(repair=True))
            self.done = np.zeros(grid.n_tiles, bool)
            self.done[self.report.ok] = True
            for k, why in sorted(self.report.damaged.items()):
                warnings.warn(f"tile {k} of the basin store {self.path} is damaged ({why}); computing it again",
                              ShiprollWarning, stacklevel=3)
                self._clear_tile(k)
        except BaseException:
            self.lock.release()
            raise

    # -- layout ---------------------------------------------------------------------------------
    def _arr(self, name):
        """The array ``name`` (handles cached: opening one costs about a millisecond)."""
        cache = self.__dict__.setdefault("_cache", {})
        if name not in cache:
            cache[name] = self.root[name]
        return cache[name]

    def _array(self, name, shape, chunks, dtype, fill, dims, row, compress="zstd", extra=None):
        from zarr.codecs import BloscCodec, ZstdCodec

        codec = {"zstd": ZstdCodec(level=1), "lz4": BloscCodec(cname="lz4", clevel=1, shuffle="noshuffle"),
                 None: None}[compress]
        arr = self.root.create_array(name, shape=shape, chunks=chunks, dtype=dtype, fill_value=fill,
                                     dimension_names=list(dims), overwrite=True, compressors=codec,
                                     attributes={**attrs(row), **(extra or {})})
        return arr

    def _create(self, text):
        g = self.grid
        # the per-cell working arrays are compressed with LZ4 (Blosc, level 1): about as fast as
        # writing them raw (170 bytes a cell), and it writes several times fewer bytes where the tails
        # are NaN-padded or the cells alike; the labels with Zstandard
        for n, (d, f, row) in CELL_VARS.items():
            self._array(n, g.shape, g.tile, d, f, DIMS, row, compress="lz4")
        for n, (d, f, row) in FINAL_VARS.items():
            self._array(n, g.shape, g.tile, d, f, DIMS, row)
        for n in TAIL_VARS:
            self._array(n, g.shape + (TAIL,), g.tile + (TAIL,), "f4", np.nan, DIMS + ("tail",), n, compress="lz4")
        # flags and digests: a few bytes a chunk, stored raw
        self._array("tile_done", g.tiles_shape, (1, 1), "i1", 0, ("tile_row", "tile_col"), "tile_done", compress=None)
        for n in ("tile_digest", "final_digest"):
            what = "results" if n == "tile_digest" else "labels"
            self._array(n, g.tiles_shape + (DIGEST_BYTES,), (1, 1, DIGEST_BYTES), "u1", 0,
                        ("tile_row", "tile_col", "digest_byte"), "tile_done", compress=None,
                        extra={"long_name": f"SHA-256 digest (first 16 bytes) of the tile's {what}", "units": "1"})
        for n, vals in (("initial_angle", g.phi), ("initial_velocity", g.dphi)):
            self._array(n, vals.shape, vals.shape, "f8", np.nan, (n,), n)[:] = vals
        self._array("tail", (TAIL,), (TAIL,), "i4", 0, ("tail",), "tail")[:] = np.arange(TAIL)
        set_attrs(self.root, {"shiproll_config": text, "shiproll_store_format": FORMAT})

    def _check_arrays(self):
        g = self.grid
        want = {n: (g.shape, d) for n, (d, _, _) in {**CELL_VARS, **FINAL_VARS}.items()}
        want.update({n: (g.shape + (TAIL,), "f4") for n in TAIL_VARS})
        want["tile_done"] = (g.tiles_shape, "i1")
        want["tile_digest"] = want["final_digest"] = (g.tiles_shape + (DIGEST_BYTES,), "u1")
        for n, (shape, dtype) in want.items():
            try:
                arr = self.root[n]
            except Exception as exc:  # noqa: BLE001 - any failure to open is lost metadata
                _refuse_metadata(self.path, f"has lost the metadata of its {n!r} array ({_short(exc)})")
            if tuple(arr.shape) != tuple(shape) or np.dtype(arr.dtype) != np.dtype(dtype):
                _refuse_metadata(self.path, f"has a {n!r} array of shape {arr.shape} and type {arr.dtype}, "
                                            f"not {shape} {dtype}")

    # -- checking -------------------------------------------------------------------------------
    def _tile_state(self, k, names, digest_name):
        """``("ok" | "todo" | "damaged", reason, flag_readable)`` of tile ``k``."""
        a, b = divmod(k, self.grid.tiles_shape[1])
        try:
            stored = np.asarray(self._arr(digest_name)[a, b, :], np.uint8)
        except Exception as exc:  # noqa: BLE001 - a damaged chunk, whatever the codec says
            return "damaged", f"its {digest_name} chunk is unreadable ({_short(exc)})"
        if not stored.any():
            return "todo", ""
        try:
            data = self.read(k, names)
        except Exception as exc:  # noqa: BLE001
            return "damaged", f"a chunk is unreadable ({_short(exc)})"
        if not np.array_equal(tile_digest(k, data, names), stored):
            return "damaged", "its data do not match the digest written with them"
        return "ok", ""

    def check(self, repair=False) -> Report:
        """Check every tile against its digest (and the final labels of a finished store)."""
        self.flush()
        rep = Report(self.path, self.grid.n_tiles)
        cols = self.grid.tiles_shape[1]
        for k in range(self.grid.n_tiles):
            state, why = self._tile_state(k, CELL_NAMES, "tile_digest")
            a, b = divmod(k, cols)
            try:
                flag = int(self._arr("tile_done")[a, b])
                flag_why = "" if flag == 1 or state != "ok" else "its tile_done flag was lost"
            except Exception as exc:  # noqa: BLE001
                flag, flag_why = 0, f"its tile_done flag is unreadable ({_short(exc)})"
            if state == "ok":
                rep.ok.append(k)
                if flag != 1:
                    rep.repaired_flags.append((k, flag_why))
                    if repair:
                        self._delete_chunks("tile_done", (a, b))
                        self._arr("tile_done")[a, b] = 1
            elif state == "todo":
                if flag == 1:
                    rep.damaged[k] = "its digest is missing although its tile_done flag is set"
                else:
                    rep.todo.append(k)
            else:
                rep.damaged[k] = why
        rep.finished = bool(self.root.attrs.get("shiproll_finished", False))
        if rep.finished:
            for k in range(self.grid.n_tiles):
                state, why = self._tile_state(k, FINAL_NAMES, "final_digest")
                if state != "ok":
                    rep.final_damaged[k] = why or "its labels were never written"
            why = self._table_state()
            if why:
                rep.final_damaged.setdefault(-1, why)
        return rep

    def _table_state(self):
        try:
            digest = _table_digest(self.root, self.root.attrs.get("shiproll_table_names", []))
        except Exception as exc:  # noqa: BLE001
            return f"the attractor table is unreadable ({_short(exc)})"
        if digest != self.root.attrs.get("shiproll_table_digest"):
            return "the attractor table does not match its digest"
        return ""

    @property
    def finished(self) -> bool:
        r = self.report
        return r.finished and r.intact and not r.todo

    # -- writing --------------------------------------------------------------------------------
    def _delete_chunks(self, name, index):
        """Remove the chunk files of one chunk (so a damaged chunk is never read-modified-written)."""
        folder = Path(self.path, name, "c", *map(str, index))
        if folder.is_dir():
            shutil.rmtree(folder)
        elif folder.exists():
            folder.unlink()

    def _clear_tile(self, k):
        self.flush()
        a, b = divmod(k, self.grid.tiles_shape[1])
        for n in CELL_NAMES + FINAL_NAMES + ("tile_done", "tile_digest", "final_digest"):
            self._delete_chunks(n, (a, b))
        self.root.attrs["shiproll_finished"] = False

    # Writes go to one background thread (in order, at most two tiles behind), so that a tile is
    # compressed and written while the main thread sorts and labels the next; every read, check and
    # close waits for them. While a tile's kernel runs (``quiet``, from ``run_tiles``) the writer
    # pauses between its steps, so that it never takes a core from the kernel's threads.
    def _gate(self):
        import threading

        if "_go" not in self.__dict__:
            self._go = threading.Event()
            self._go.set()
        return self._go

    def _step(self):
        """In the writer: wait while a kernel runs."""
        self._gate().wait()

    @contextmanager
    def quiet(self):
        """Pause the writer between its steps for the duration of the block (a tile's kernel)."""
        self._gate().clear()
        try:
            yield
        finally:
            self._gate().set()

    def _submit(self, job, *args):
        from collections import deque
        from concurrent.futures import ThreadPoolExecutor

        if "_writer" not in self.__dict__:
            self._writer, self._pending = ThreadPoolExecutor(1, thread_name_prefix="shiproll-store"), deque()
        self._gate().set()
        while len(self._pending) >= 2:
            self._pending.popleft().result()
        self._pending.append(self._writer.submit(job, *args))

    def flush(self):
        """Wait for the writes in flight (and raise the first error among them)."""
        self._gate().set()
        pending = self.__dict__.get("_pending")
        while pending:
            pending.popleft().result()

    def write(self, k, arrays):
        self._submit(self._write_now, k, arrays)
        self.done[k] = True

    def _set_many(self, items):
        """Write ``[(name, selection, values), ...]`` together (one trip through zarr's event loop)."""
        arrays = [(self._arr(n), sel, v) for n, sel, v in items]
        try:
            import asyncio

            from zarr.core.sync import sync

            async def all_of():
                await asyncio.gather(*[arr._async_array.setitem(sel, v) for arr, sel, v in arrays])

            sync(all_of())
        except (AttributeError, ImportError):  # pragma: no cover - a zarr without the async handle
            for arr, sel, v in arrays:
                arr[sel] = v

    def _put_tile(self, k, arrays):
        """Write tile ``k`` of each array in ``arrays`` ({name: values}) as whole chunks, encoded by the
        array's own codecs (a tile is one chunk of every array, so nothing is read back or merged);
        zarr's general ``setitem`` where this zarr lacks the pieces."""
        a, b = divmod(k, self.grid.tiles_shape[1])
        try:
            import asyncio

            from zarr.core.buffer import default_buffer_prototype
            from zarr.core.sync import sync

            proto = default_buffer_prototype()
            jobs = []
            for n, v in arrays.items():
                aa = self._arr(n)._async_array
                v = np.asarray(v)
                if n in _PER_TILE:                     # one chunk per tile: (1, 1[, bytes])
                    v = v.reshape((1, 1) + v.shape)
                coords = (a, b) + (0,) * (v.ndim - 2)
                spec = aa.metadata.get_chunk_spec(coords, aa.config, proto)
                dtype = self._arr(n).dtype
                if v.shape != tuple(spec.shape):      # an edge tile: pad the chunk with the fill value
                    full = np.full(spec.shape, self._arr(n).fill_value, dtype)
                    full[tuple(slice(0, m) for m in v.shape)] = v
                    v = full
                v = np.ascontiguousarray(v, dtype)
                encode = self._encoder(n)
                if encode is not None:                 # raw or Blosc: encoded here, written as a file
                    self._write_chunk(n, aa.metadata.encode_chunk_key(coords), encode(v))
                    continue
                jobs.append((aa, coords, spec, proto.nd_buffer.from_numpy_array(v)))
            if not jobs:
                return

            async def put(aa, coords, spec, buf):
                (data,) = await aa.codec_pipeline.encode([(buf, spec)])
                await (aa.store_path / aa.metadata.encode_chunk_key(coords)).set(data)

            async def all_of():
                await asyncio.gather(*[put(*j) for j in jobs])

            sync(all_of())
        except (AttributeError, ImportError, TypeError):  # pragma: no cover - another zarr layout
            rows, cols = self.grid.tile_slices(k)
            self._set_many([(n, (a, b) if n in _PER_TILE else (rows, cols), v) for n, v in arrays.items()])

    def _encoder(self, name):
        """A function from a chunk (C-ordered numpy array) to its bytes under the array's codecs, where they are
        the plain little-endian bytes with or without Blosc (the chunks this store writes per tile); None for
        other codecs (zarr's pipeline encodes those). Blosc frames carry their own parameters, so zarr reads
        the chunk back whatever encoder wrote it."""
        cache = self.__dict__.setdefault("_encoders", {})
        if name not in cache:
            cache[name] = _chunk_encoder(self._arr(name).metadata)
        return cache[name]

    def _write_chunk(self, name, key, data: bytes):
        """Write one encoded chunk as its file (``<store>/<array>/<key>``). Not atomic: a chunk cut short by a
        kill fails its tile's digest, and the tile's done flag is only written after its data."""
        path = Path(self.path, name, *key.split("/"))
        made = self.__dict__.setdefault("_dirs", set())
        if path.parent not in made:
            path.parent.mkdir(parents=True, exist_ok=True)
            made.add(path.parent)
        with open(path, "wb") as f:
            f.write(data)

    def _write_now(self, k, arrays):
        self._step()
        digest = tile_digest(k, arrays, CELL_NAMES)
        self._step()
        self._put_tile(k, {n: arrays[n] for n in CELL_NAMES})
        self._step()
        # digest and flag after the data, together: a run stopped between the two leaves either a
        # digest without its flag (the check finds the data and sets the flag) or a flag without its
        # digest (the check reports the tile and computes it again)
        self._put_tile(k, {"tile_digest": digest, "tile_done": np.int8(1)})

    def read(self, k, names):
        self.flush()
        rows, cols = self.grid.tile_slices(k)
        arrays = [self._arr(n) for n in names]
        try:
            import asyncio

            from zarr.core.sync import sync

            async def all_of():
                return await asyncio.gather(*[arr._async_array.getitem((rows, cols)) for arr in arrays])

            values = sync(all_of())
        except (AttributeError, ImportError):  # pragma: no cover
            values = [arr[rows, cols] for arr in arrays]
        return {n: np.asarray(v) for n, v in zip(names, values)}

    def write_final(self, k, arrays, final=True):
        typed = {n: np.asarray(a, dtype=FINAL_VARS[n][0]) for n, a in arrays.items()}
        self._submit(self._write_final_now, k, typed, final)

    def _write_final_now(self, k, arrays, final):
        # labels and their digest in one trip: the store is marked finished only after every tile, and
        # a digest that does not match its labels (a run stopped half-way) is found by the check
        self._step()
        self._put_tile(k, {**arrays, "final_digest": tile_digest(k, arrays, FINAL_NAMES)} if final else arrays)

    def put(self, name, array, dims, attr_row=None, extra=None):
        """Write a whole array ``name`` (attributes of ``attr_row`` and ``extra`` set as it is created)."""
        array = np.asarray(array)
        dims = (dims,) if isinstance(dims, str) else tuple(dims)
        if array.dtype.kind == "U":
            arr = self.root.create_array(name, shape=array.shape, dtype=str, dimension_names=list(dims), overwrite=True,
                                         attributes={**attrs(attr_row or name), **(extra or {})})
        else:
            arr = self._array(name, array.shape, array.shape if array.ndim else (), array.dtype, 0, dims,
                              attr_row or name, extra=extra)
        arr[...] = array

    def finish(self, names, meta):
        """Mark the store finished: digest of the table arrays ``names`` and the run's attributes."""
        self.flush()
        set_attrs(self.root, {**meta, "shiproll_table_names": list(names),
                                "shiproll_table_digest": _table_digest(self.root, names), "shiproll_finished": True})

    def dataset(self, public, dask=False):
        """The result, opened lazily from the store (dask arrays chunked by tile if ``dask``)."""
        import xarray as xr

        chunks = dict(zip(DIMS, self.grid.tile)) if dask else None
        ds = xr.open_dataset(self.path, engine="zarr", consolidated=False, chunks=chunks)
        names = self.root.attrs.get("shiproll_table_names", [])
        return ds[[v for v in ds.data_vars if v in public or v in names]]

    def close(self):
        try:
            self.flush()          # tiles finished before an error or a stop are kept
        finally:
            if "_writer" in self.__dict__:
                self._writer.shutdown()
            self.lock.release()


def _table_digest(root, names):
    h = hashlib.blake2b(digest_size=DIGEST_BYTES)
    for n in sorted(names):
        a = np.asarray(root[n][...])
        h.update(f"{n} {a.dtype.str} {a.shape}".encode())
        h.update(a.tobytes() if a.dtype.kind != "U" else "\x00".join(a.ravel().tolist()).encode())
    return h.hexdigest()


def _is_new(path: Path) -> bool:
    return not path.exists() or (path.is_dir() and not any(path.iterdir()))


def _check_config(path, text):
    import zarr

    if not Path(path).is_dir():
        _refuse_metadata(path, "is a file, not a store folder")
    try:
        group = zarr.open_group(path, mode="r")
        old = group.attrs.get("shiproll_config")
        fmt = group.attrs.get("shiproll_store_format")
    except Exception as exc:  # noqa: BLE001 - a folder that is not a readable Zarr group
        _refuse_metadata(path, f"has no readable group metadata (zarr.json: {_short(exc)})")
    if old is None:
        _refuse_metadata(path, "holds no shiproll basin run (its settings are missing from zarr.json)")
    if old != text:
        raise ValueError(f"the store {path} holds a run with other settings; pass overwrite=True "
                         "(or --overwrite) to start again, or choose a new store path")
    if fmt != FORMAT:
        _refuse_metadata(path, f"was written in store format {fmt}, not {FORMAT}")


def open_config(path) -> dict:
    """Settings of the run held by a store (for checking it without the scenario)."""
    import zarr

    _is = Path(path)
    if not _is.is_dir():
        raise ValueError(f"there is no basin store at {path}; give the folder a basin run wrote (-o)")
    try:
        text = zarr.open_group(str(path), mode="r").attrs.get("shiproll_config")
    except Exception as exc:  # noqa: BLE001
        _refuse_metadata(path, f"has no readable group metadata (zarr.json: {_short(exc)})")
    if text is None:
        _refuse_metadata(path, "holds no shiproll basin run (its settings are missing from zarr.json)")
    return json.loads(text)


def verify(path):
    """Check a basin store against its digests without changing it.

    Parameters
    ----------
    path : str or path
        A store written by :func:`shiproll.basins.compute`.

    Returns
    -------
    (Report, Grid)
        ``report.intact`` is True when every finished tile (and, in a finished store, every label
        tile and the attractor table) matches its digest; ``report.lines(grid)`` gives one sentence
        per damaged tile; ``report.todo`` lists tiles never finished.

    Examples
    --------
    >>> import shiproll as sr, tempfile, os
    >>> m = sr.RollModel.from_capsize_angle(1.0, 1.2, zeta=0.1)
    >>> where = os.path.join(tempfile.mkdtemp(), "b.zarr")
    >>> _ = sr.basins.compute(m, sr.HarmonicMoment(0.05, 0.9), phi=(-1, 1, 8), dphi=(-1, 1, 8), periods=10,
    ...                       store=where)
    >>> sr.basins.verify(where)[0].intact
    True
    """
    import zarr

    from .grid import Grid

    cfg = open_config(path)
    grid = Grid(np.asarray(cfg["phi"], float), np.asarray(cfg["dphi"], float), tuple(cfg["tile"]))
    sink = ZarrSink.__new__(ZarrSink)
    sink.grid, sink.path = grid, str(path)
    sink.root = zarr.open_group(str(path), mode="r")
    sink._check_arrays()
    return sink.check(repair=False), grid
