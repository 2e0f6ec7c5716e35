"""grangas_validation — the reproduction of Moon, Shattuck & Swift, PRE 64, 031303 (2001), kept
apart from the product (not installed): the paper's statements checked against tables of runs
with their verdicts (claims.py, density.py, table.py), the tables themselves (data.py), and the
evidence beside them (transient.py, modes.py, runs.py). It reads runs through the installed
package ``grangas``; docs/reproduction/ is generated from it (validation/README.md).

    PYTHONPATH=validation:python:build/python python3 -m grangas_validation table ...
"""
