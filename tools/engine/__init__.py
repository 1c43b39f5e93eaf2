"""The campaign engine: a campaign is a list of independent, seeded shards (one call of
build/bin/campaign each, with a JSON result) run on Dask distributed and merged in shard order."""
