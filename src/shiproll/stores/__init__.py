"""What a resumable computation needs, whatever it computes: one writer at a time (:mod:`.lock`), digests
that tell a damaged piece (:mod:`.digest`), and tasks spread over a dask cluster with lost workers' work
resubmitted (:mod:`.cluster`).

For developers
--------------
Basin maps (:mod:`shiproll.basins.store`) and seaway realisations (:mod:`shiproll.seaway.store`) both build
on this package; neither borrows from the other.
"""
