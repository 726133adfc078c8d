"""Writers of the studies' folders: a study's result object in, its files out.

The studies compute data and return it (result objects with ``to_pandas()``, DataFrames with
units in ``attrs['units']``); the writers here turn a result into the folder a command writes
(CSV tables, JSON summaries, figures drawn by :mod:`rollplane.plots`, reports by
:mod:`rollplane.report`). The command line calls them; so does a result's ``write`` method,
through :func:`rollplane.results.write_result`, which looks them up here by name so that the
studies never import a face (docs/architecture.md).
"""
