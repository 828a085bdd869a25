# One image for the API and the Dask scheduler and workers: the workers import the same
# service.jobs.tasks.run_job the API submits, so they must run the same code.
FROM python:3.11-slim

ENV PYTHONDONTWRITEBYTECODE=1 \
    PYTHONUNBUFFERED=1 \
    PIP_NO_CACHE_DIR=1 \
    STICKSLIP_DATA_DIR=/data \
    STICKSLIP_HOST=0.0.0.0 \
    STICKSLIP_PORT=8000 \
    # numba's cache of the compiled kernel, writable by the unprivileged user
    NUMBA_CACHE_DIR=/tmp/numba

WORKDIR /app
COPY pyproject.toml setup.py README.md ./
COPY simcore ./simcore
COPY service ./service
COPY migrations ./migrations
# not editable: the build copies migrations/ into the package (setup.py)
RUN pip install '.[dask]' \
    && useradd --create-home --uid 1000 stickslip \
    && mkdir -p /data \
    && chown stickslip /data
USER stickslip
VOLUME ["/data"]
EXPOSE 8000

HEALTHCHECK --interval=10s --timeout=3s --start-period=20s \
    CMD python -c "import urllib.request,sys; sys.exit(urllib.request.urlopen('http://127.0.0.1:8000/readyz').status != 200)"

# migrations are an explicit step, run before serving (as `make run` does)
CMD ["sh", "-c", "stickslip migrate --data-dir \"$STICKSLIP_DATA_DIR\" && exec stickslip serve --host \"$STICKSLIP_HOST\" --port \"$STICKSLIP_PORT\" --data-dir \"$STICKSLIP_DATA_DIR\""]
