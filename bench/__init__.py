"""Benchmarks, run by ``python -m bench`` (``make bench``); not part of the test suite.

Every module ``bench/bench_*.py`` with a ``main()`` is run in name order.
"""
