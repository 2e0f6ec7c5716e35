"""The paper's figures, in order, and the function that draws each (see the fig_* modules).

A drawing function takes (Recorder, Selection), draws into rec.figure(), and raises
CannotDraw("reason") when the runs cannot feed it."""
from dataclasses import dataclass
from typing import Callable

from grangas_plots import (fig_collapse, fig_correlation_long, fig_correlation_short,
                           fig_distribution, fig_sonine, fig_theory)


@dataclass(frozen=True)
class FigureSpec:
    number: int
    slug: str
    title: str
    draw: Callable


FIGURES = [
    FigureSpec(1, "a2_theory", "a2 of the hard-sphere and pseudo-Maxwell theories against e",
               fig_theory.fig01_a2_theory),
    FigureSpec(2, "distribution", "speed distribution f(c) with Maxwell-Boltzmann",
               fig_distribution.fig02_distribution),
    FigureSpec(3, "deviation", "deviation g(c) from Maxwell-Boltzmann",
               fig_distribution.fig03_deviation),
    FigureSpec(4, "a2_vs_e", "a2 of the simulation, HS theory and MM theory against e",
               fig_sonine.fig04_a2_vs_e),
    FigureSpec(5, "sonine_vs_e", "Sonine coefficients a2 ... a5 against e",
               fig_sonine.fig05_sonine_coefficients),
    FigureSpec(6, "sonine_series", "g(c) against the truncated Sonine series",
               fig_distribution.fig06_sonine_series),
    FigureSpec(7, "a2_vs_density", "a2 against density with the HS prediction",
               fig_sonine.fig07_a2_vs_density),
    FigureSpec(8, "a4_vs_density", "a4 against density", fig_sonine.fig08_a4_vs_density),
    FigureSpec(9, "tails", "high-energy tails of f~(c) against exp(-Ac^2) and exp(-A'c^3/2)",
               fig_distribution.fig09_tails),
    FigureSpec(10, "long_range_by_e", "long-range parallel velocity correlation by e",
               fig_correlation_long.fig10_long_range_by_e),
    FigureSpec(11, "long_range_by_density", "long-range parallel velocity correlation by density",
               fig_correlation_long.fig11_long_range_by_density),
    FigureSpec(12, "short_range_pre", "short-range pre-collisional parallel correlation",
               fig_correlation_short.fig12_short_range_pre),
    FigureSpec(13, "short_range_post", "short-range post-collisional parallel correlation",
               fig_correlation_short.fig13_short_range_post),
    FigureSpec(14, "contact_vs_e", "pre/post correlations at r = 1.053 and at contact against e",
               fig_correlation_short.fig14_contact_vs_e),
    FigureSpec(15, "contact_vs_density",
               "pre/post correlations at r = 1.053 and at contact against density",
               fig_correlation_short.fig15_contact_vs_density),
    # Not the paper's: the collision counts near collapse (docs/collapse.md).
    FigureSpec(110, "approach_speed", "collisions per decade of the normal approach speed",
               fig_collapse.fig110_approach_speed),
]
