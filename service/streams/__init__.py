"""Live streams: surface samples in, the bit's estimate and stick-slip events out.

A stream lives in the API process that opened it (its filter state, its subscribers, its
archive being written): it is not shared between processes or kept across a restart (the
restart closes its archive, :mod:`.archive`). Limits (service/config.py): open streams,
sample rate, samples per batch.
"""
