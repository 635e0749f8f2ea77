"""Parameter studies: the study file's schema, what each method computes per case, the resumable store of
finished cases and the runner (process pool or Dask)."""
