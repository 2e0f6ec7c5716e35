"""The two tables of report.html: the parameters of each run and its key numbers against
theory. Cells are HTML strings; every number comes from the run's summary.json."""
import html
import math
import os

from grangas import theory


def num(x, digits=4):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "&mdash;"
    return f"{x:.{digits}g}"


def pm(run, key, digits=4, err_key=None):
    """'mean ± se' of a {mean, std, se, ...} summary entry (measure/blocking: the standard error
    of the mean), with the spread over data sets as 'std s' beneath (the paper's error bar) and
    a mark when the data sets are correlated (*) or the blocking found no plateau (lower bound,
    ≥); an entry without se (older runs) shows mean ± std. With err_key: value ± err_key."""
    if err_key is not None:
        mean, err = run.number(key), run.number(err_key)
        if not math.isfinite(mean):
            return "&mdash;"
        return f"{num(mean, digits)} &plusmn; {num(err, 2)}"
    mean, std, se = (run.number(f"{key}.{k}") for k in ("mean", "std", "se"))
    if not math.isfinite(mean):
        return "&mdash;"
    if not math.isfinite(se):
        return f"{num(mean, digits)} &plusmn; {num(std, 2)} <span class=\"note\">(std)</span>"
    mark = ""
    if run.value(f"{key}.converged", True) is False:
        mark = '<span class="warn" title="blocking found no plateau: se is a lower bound">&ge;</span>'
    elif run.value(f"{key}.correlated", False):
        tau = run.number(f"{key}.tau_int")
        mark = f'<span class="warn" title="correlated data sets, tau_int = {num(tau, 2)}">*</span>'
    return (f"{num(mean, digits)} &plusmn; {mark}{num(se, 2)}"
            f'<br><span class="note">std {num(std, 2)}</span>')


def run_warnings(run):
    """The warnings of a run's summary.json (correlated data sets, blocking without a plateau,
    guarded fraction above 1 %); for a summary without the list, the guarded-fraction check."""
    warnings = run.value("warnings")
    if isinstance(warnings, list):
        return [str(w) for w in warnings]
    guarded = run.number("collapse.guarded_fraction")
    if math.isfinite(guarded) and guarded > 0.01:
        return [f"warning: {100 * guarded:.2f} % of the collisions were guarded"]
    return []


def theory_line(text):
    return f'<br><span class="th">{text}</span>'


def _wall_seconds(run):
    """MD keeps it in events.wall_seconds, DSMC in dsmc.wall_seconds."""
    wall = run.number("events.wall_seconds")
    return wall if math.isfinite(wall) else run.number(f"{run.method}.wall_seconds")


def parameter_rows(runs, out_dir):
    head = ["run", "method", "N", "L/&sigma;", "&nu;", "&nu;/&nu;<sub>0</sub>", "e",
            "data sets", "&Delta;t (1/&omega;)", "F (Eq. 3)", "seed", "wall s"]
    rows = []
    for r in runs:
        rel = os.path.relpath(r.path, out_dir)
        rows.append([
            f'<a href="{html.escape(rel)}/summary.json">{html.escape(r.path.name)}</a>',
            r.method.upper(), str(r.n_particles), num(r.box_length, 5),
            num(r.volume_fraction, 4), num(r.volume_fraction / theory.NU0, 3),
            num(r.restitution, 3), str(r.data_sets),
            num(r.config["run.data_set_interval"], 3),
            num(r.number("noise_strength"), 4), str(r.value("seed", "")),
            num(_wall_seconds(r), 3)])
    return head, rows


def key_number_rows(runs):
    head = ["run", "e", "&nu;/&nu;<sub>0</sub>", "T", "&omega; (Enskog)", "p/(nT) (Enskog)",
            "guarded",
            "a<sub>2</sub> (a<sub>2</sub><sup>HS</sup>, a<sub>2</sub><sup>MM</sup>)",
            "a<sub>3</sub>", "a<sub>4</sub>", "a<sub>5</sub>", "tail &beta;", "&alpha;",
            "contact pre / post"]
    rows = []
    for r in runs:
        e = r.restitution
        omega_e = r.number("collision_frequency.enskog")
        omega = r.number("collision_frequency.mean")
        ratio = omega / omega_e if omega_e else math.nan
        z_e = r.number("pressure.enskog")
        if not math.isfinite(z_e):  # a method that does not measure the pressure (DSMC)
            z_e = theory.compressibility_factor(e, r.volume_fraction)
        a2_hs = r.number("theory.a2_hs")
        a2_mm = r.number("theory.a2_mm")
        if not math.isfinite(a2_hs):
            a2_hs, a2_mm = float(theory.a2_hs(e)), float(theory.a2_mm(e))
        rows.append([
            html.escape(r.path.name), num(e, 3), num(r.volume_fraction / theory.NU0, 3),
            pm(r, "temperature") + theory_line(f"target {num(r.number('temperature.target'))}"),
            pm(r, "collision_frequency") + theory_line(f"{num(omega_e)} (ratio {num(ratio, 4)})"),
            pm(r, "pressure") + theory_line(num(z_e)),
            _guarded(r),
            pm(r, "sonine.a2", 3) + theory_line(f"{num(a2_hs, 3)}, {num(a2_mm, 3)}"),
            pm(r, "sonine.a3", 2), pm(r, "sonine.a4", 2), pm(r, "sonine.a5", 2),
            pm(r, "tail.beta", 3, "tail.beta_err") + theory_line("3/2 (van Noije-Ernst)"),
            pm(r, "correlation.alpha", 3, "correlation.alpha_err") +
            theory_line("0.2&ndash;0.3 (paper)"),
            pm(r, "correlation.contact_pre", 3, "correlation.contact_pre_std") + "<br>" +
            pm(r, "correlation.contact_post", 3, "correlation.contact_post_std"),
        ])
    return head, rows


def _guarded(run):
    """The fraction of collisions made elastic by the guard (warned above 1 %)."""
    g = run.number("collapse.guarded_fraction")
    if not math.isfinite(g):
        return "&mdash;"
    text = f"{100 * g:.2g} %"
    return f'<span class="warn">{text}</span>' if g > 0.01 else text


def warning_items(runs):
    """<li> items 'run: warning' for every warning of every run."""
    return [f'<li class="warn">{html.escape(r.path.name)}: {html.escape(w)}</li>'
            for r in runs for w in run_warnings(r)]


def table(head, rows, css_class):
    out = [f'<table class="{css_class}"><thead><tr>']
    out += [f"<th>{h}</th>" for h in head]
    out.append("</tr></thead><tbody>")
    for row in rows:
        out.append("<tr>" + "".join(f"<td>{c}</td>" for c in row) + "</tr>")
    out.append("</tbody></table>")
    return "".join(out)
