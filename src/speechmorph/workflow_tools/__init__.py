"""Glue between the Snakemake workflow and the package: corpus id discovery, logging, dvc.yaml."""
