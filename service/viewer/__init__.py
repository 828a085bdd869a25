"""The Lichtblick web app, prebuilt, shipped as package data and served at ``/viewer/`` by
:mod:`service.api.routes.viewer` (same origin as the archives: no CORS, no internet).

``lichtblick/`` is the static production build, unchanged; ``LICENSE`` is its licence (MPL
2.0) and ``README.md`` says which commit it was built from and how to replace it.
"""

from pathlib import Path

VIEWER_DIR = Path(__file__).resolve().parent
BUILD_DIR = VIEWER_DIR / "lichtblick"
