"""Fig. 1: the predicted second Sonine coefficient a2 against e (needs no run)."""
import numpy as np

from grangas import theory

E_GRID = np.linspace(0.0, 1.0, 201)


def fig01_a2_theory(rec, sel):
    _, ax = rec.figure()
    rec.curve(ax, E_GRID, theory.a2_hs(E_GRID), label=r"$a_2^{HS}(e)$, Eq. 12 (corrected $1-e$)",
              formula="16(1-e)(1-2e^2)/(73+56d-24ed-105e+30(1-e)e^2), d=3",
              color="k", linestyle="-")
    rec.curve(ax, E_GRID, theory.a2_mm(E_GRID), label=r"$a_2^{MM}(e) = (1-e^2)^2/4$, Eq. 16",
              formula="(1-e^2)^2/4", color="k", linestyle="--")
    rec.curve(ax, E_GRID, theory.a2_hs_as_printed(E_GRID),
              label=r"Eq. 12 as printed, $(1-e^2)$", formula="16(1-e^2)(1-2e^2)/D, d=3",
              color="0.6", linestyle=":")
    ax.axhline(0.0, color="0.8", linewidth=0.8)
    ax.axvline(theory.E_CROSSOVER, color="0.8", linewidth=0.8, linestyle="-.")
    ax.set_xlabel(r"coefficient of restitution $e$")
    ax.set_ylabel(r"$a_2$")
    ax.set_xlim(0, 1)
    ax.legend()
    rec.note("docs/theory.md derives the (1 - e) numerator of Eq. 12; the printed (1 - e^2) "
             "form is dotted for comparison. The vertical line is e = 1/sqrt(2).")
