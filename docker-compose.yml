# The service scaled out: the API (the only process that opens the DuckDB file), a Dask
# scheduler and two Dask workers. Workers share no filesystem with the API: job specs go
# to them and summaries plus archive bytes come back through Dask. An optimisation is
# cut into chunks of cells spread over both workers (README, "On a cluster"); to add a
# worker copy worker-2 under a new name and --name (Dask needs unique worker names).
#
#   docker compose up --build        then  http://localhost:8000/docs
#   STICKSLIP_API_TOKEN=... docker compose up   to require a bearer token on mutations

x-image: &image
  image: stickslip:latest

services:
  api:
    <<: *image
    build: .
    environment:
      STICKSLIP_EXECUTOR: dask://scheduler:8786
      STICKSLIP_DATA_DIR: /data
      STICKSLIP_API_TOKEN: ${STICKSLIP_API_TOKEN:-}
      STICKSLIP_WORKERS: "2"
    ports:
      - "8000:8000"
    volumes:
      - stickslip-data:/data
    depends_on:
      scheduler:
        condition: service_started
      worker-1:
        condition: service_started
      worker-2:
        condition: service_started
    restart: unless-stopped

  scheduler:
    <<: *image
    command: ["dask", "scheduler", "--host", "0.0.0.0", "--port", "8786", "--no-dashboard"]
    healthcheck:
      disable: true
    expose:
      - "8786"
    restart: unless-stopped

  worker-1: &worker
    <<: *image
    command: ["dask", "worker", "tcp://scheduler:8786", "--nworkers", "1", "--nthreads", "1",
              "--name", "worker-1", "--no-dashboard"]
    environment:
      # the nanny starts each worker with MALLOC_TRIM_THRESHOLD_=65536, which also pins
      # glibc's mmap threshold at 128 kB: a long run's arrays are then mapped and unmapped
      # again and again, ~1.7x slower than in a plain process (README, "On a cluster");
      # these let malloc keep them (bench/cluster.py starts workers the same way)
      DASK_DISTRIBUTED__NANNY__PRE_SPAWN_ENVIRON: >-
        {"MALLOC_TRIM_THRESHOLD_": "134217728", "MALLOC_MMAP_THRESHOLD_": "33554432"}
    healthcheck:
      disable: true
    depends_on:
      - scheduler
    restart: unless-stopped

  worker-2:
    <<: *worker
    command: ["dask", "worker", "tcp://scheduler:8786", "--nworkers", "1", "--nthreads", "1",
              "--name", "worker-2", "--no-dashboard"]

volumes:
  stickslip-data:
