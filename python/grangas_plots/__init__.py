"""grangas_plots — figures and reports of grangas runs (Moon, Shattuck & Swift, PRE 64, 031303).

Run with ``python3 -m grangas_plots figures DIR... --out FIGDIR`` (what ``grangas figures``
does, and ``grangas reproduce`` after its sweep). The reproduction of the paper's statements is
not here but in validation/ (not installed). Modules:

* ``loader``        run directories -> ``Run`` objects (summary.json, config.toml, results.h5)
* ``selection``     which runs feed which figure (e sweep at one density, density sweeps)
* theory curves come from ``grangas.theory`` (the C++ src/theory, docs/python.md)
* ``recorder``      draws a series and remembers the plotted arrays and their source (sidecar)
* ``fig_*``         one module per figure family (theory, distribution, sonine, correlations)
* ``registry``      the list of the paper's figures and the functions that draw them
* ``figures``       draws every figure the runs can feed, reports the others with the reason
* ``report``        the one-page HTML report
"""

__version__ = "0.1.0"
