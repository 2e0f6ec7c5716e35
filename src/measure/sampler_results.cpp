// measure/sampler_results.cpp — the ResultSet (curves with units and equations) of a Sampler.
#include <cmath>

#include "measure/sampler.hpp"

namespace grangas::measure {
namespace {

ResultCurve curve(const std::string& group, const std::string& name, const std::string& axis,
                  const CurveStats& s, Meta meta) {
  return {group, name, axis, std::move(meta), s.per_set(), s.mean(), s.std(), s.count()};
}

}  // namespace

namespace {

// Entries [first, first + count) of every row of s, as a curve of their own.
CurveStats slice(const CurveStats& s, std::size_t first, std::size_t count) {
  CurveStats out;
  for (const auto& row : s.per_set())
    out.add(std::vector<double>(row.begin() + std::ptrdiff_t(first),
                                row.begin() + std::ptrdiff_t(first + count)));
  return out;
}

}  // namespace

// A mixture's group species/NAME per species: T_s, T_s / T, a_1..a_3 per data set and f_s(c).
void Sampler::add_species_results(ResultSet& rs) const {
  const char* names[kSpeciesValues] = {"temperature", "temperature_ratio", "a1", "a2", "a3"};
  const Meta metas[kSpeciesValues] = {
      {"species temperature T_s = m_s <|v - u|^2>_s / 3, u the centre-of-mass velocity",
       "m (sigma/time)^2", "Eq. 6 per species"},
      {"T_s / T, T = sum_s x_s T_s", "1", ""},
      {"a_1 of the species in its own thermal units c^2 = m_s |v - u|^2 / (2 T_s)", "1", "Eq. 20"},
      {"a_2 of the species in its own thermal units", "1", "Eq. 20"},
      {"a_3 of the species in its own thermal units", "1", "Eq. 20"}};
  for (std::size_t s = 0; s < species_.size(); ++s) {
    const std::string group = "species/" + species_.names[s];
    for (int v = 0; v < kSpeciesValues; ++v)
      rs.curves.push_back(curve(group, names[v], "",
                                slice(species_values_, s * kSpeciesValues + std::size_t(v), 1),
                                metas[v]));
    rs.axes.push_back({group,
                       "c",
                       bins_.centres(),
                       {"bin centre of c = sqrt(m_s / (2 T_s)) |v - u|", "1", "Eq. 5-6"}});
    rs.curves.push_back(curve(
        group, "f", "c", slice(species_f_, s * bins_.n, bins_.n),
        {"speed distribution f_s(c) of the species, int f dc = 1", "1", "Eq. 22 per species"}));
  }
}

ResultSet Sampler::results() const {
  ResultSet rs;
  rs.summary = summary_json();
  if (!species_.empty()) add_species_results(rs);
  const std::string eq6 = "Eq. 6";
  rs.curves.push_back(
      curve("data_sets", "time", "", time_, {"time of the data set", "sigma sqrt(m/T0)", ""}));
  rs.curves.push_back(curve("data_sets", "temperature", "", temperature_,
                            {"granular temperature T = <|v - <v>|^2>/3", "m (sigma/time)^2", eq6}));
  rs.curves.push_back(
      curve("data_sets", "n_particles", "", n_particles_, {"particles N", "1", ""}));
  rs.curves.back().integer = true;

  rs.axes.push_back({"distribution",
                     "c",
                     bins_.centres(),
                     {"bin centre of c = |v - <v>|/sqrt(2T)", "1", "Eq. 5-6"}});
  rs.axes.push_back({"distribution", "c_edges", bins_.edges(), {"bin edges of c", "1", "Eq. 18"}});
  rs.curves.push_back(
      curve("distribution", "f", "c", f_,
            {"speed distribution f(c), int f dc = 1 (counts / (N dc))", "1", "Eq. 22"}));
  rs.curves.push_back(
      curve("distribution", "g", "c", g_,
            {"deviation from MB, counts / (N int_bin f_MB dc) - 1, exact bin integral", "1",
             "Eq. 18 (A4)"}));
  rs.curves.push_back(curve(
      "distribution", "f_tilde", "c", f_tilde_,
      {"3D distribution f~(c) = f/(4 pi c^2), normalised to its maximum", "1", "Eq. 22, Fig. 9"}));
  CurveStats pooled;
  pooled.add(pooled_counts_);
  rs.curves.push_back(
      curve("distribution", "pooled_counts", "c", pooled,
            {"particles per bin summed over all data sets (tail fit input)", "1", "Fig. 9"}));

  std::vector<double> k(cfg_.sonine_order);
  for (int i = 0; i < cfg_.sonine_order; ++i) k[i] = i + 1;
  rs.axes.push_back({"sonine", "k", k, {"Sonine order k", "1", "Eq. 8"}, true});
  rs.curves.push_back(
      curve("sonine", "orthogonality", "k", son_orth_,
            {"a_k = <S_k(c^2)> 2^k k!/(2k+1)!!, mean over particles", "1", "Eq. 20"}));
  rs.curves.push_back(curve("sonine", "recursion", "k", son_rec_,
                            {"a_k from the moments <c^2k> (a_1 term kept)", "1", "Eq. 21 / B5"}));
  rs.curves.push_back(
      curve("sonine", "histogram", "k", son_hist_,
            {"a_k by Eq. 20 integrated over the histogram (bin midpoints)", "1", "Eq. 20"}));

  const TailFit t = tail_fit();
  const Meta tail{"tail fit ln f~ = C - A c^beta over the tail window", "1", "Fig. 9"};
  rs.scalars.push_back({"distribution", "tail_beta", t.ok ? t.beta : NAN, tail});
  rs.scalars.push_back({"distribution", "tail_beta_err", t.ok ? t.beta_err : NAN, tail});
  rs.scalars.push_back({"distribution", "tail_A", t.ok ? t.A : NAN, tail});

  if (!corr_) return rs;
  const Shells& sh = corr_->shells();
  const int ne = corr_->exact_shells();
  const std::string units = "T (values are <v1|| v2||>/T = 2 <c1|| c2||>)";
  rs.axes.push_back(
      {"correlation", "r", sh.centres(sh.n), {"shell midpoint r", "sigma", "Eq. 25"}});
  rs.axes.push_back(
      {"correlation", "r_edges", sh.edges(sh.n), {"shell edges [r, r + dr)", "sigma", "Eq. 25"}});
  rs.axes.push_back({"correlation",
                     "r_exact",
                     sh.centres(ne),
                     {"midpoints of the exactly summed shells", "sigma", "Eq. 25"}});
  rs.curves.push_back(curve(
      "correlation", "parallel", "r", par_,
      {"parallel velocity correlation <v1|| v2||>/T, all pairs", units, "Eq. 23-25, Fig. 10-11"}));
  rs.curves.push_back(curve("correlation", "g_r", "r", gr_, {"pair distribution g(r)", "1", ""}));
  rs.curves.push_back(
      curve("correlation", "pre", "r_exact", pre_,
            {"parallel correlation of approaching pairs (r12.v12 < 0)", units, "Eq. 25, Fig. 12"}));
  rs.curves.push_back(
      curve("correlation", "post", "r_exact", post_,
            {"parallel correlation of separating pairs (r12.v12 > 0)", units, "Eq. 25, Fig. 13"}));
  rs.curves.push_back(curve("correlation", "pre_fraction", "r_exact", pre_fraction_,
                            {"fraction of approaching pairs in the shell", "1", ""}));
  rs.axes.push_back({"correlation",
                     "contact_kind",
                     {0, 1},
                     {"0 = pre-collisional, 1 = post-collisional", "1", ""},
                     true});
  rs.curves.push_back(curve(
      "correlation", "contact_per_set", "contact_kind", contact_set_,
      {"5th-order polynomial through 1 < r < 2 at r = sigma, per data set", units, "Fig. 14-15"}));
  const PowerLawFit p = power_law_fit();
  const ContactFit cp = contact_fit(true), cq = contact_fit(false);
  const Meta pl{"exponent of <v1|| v2||> ~ r^-(1+alpha) over the power-law window", "1",
                "Sec. IV B 1"};
  rs.scalars.push_back({"correlation", "alpha", p.ok ? p.alpha : NAN, pl});
  rs.scalars.push_back({"correlation", "alpha_err", p.ok ? p.alpha_err : NAN, pl});
  const Meta ct{"contact value from the mean curve, 5th-order polynomial through 1 < r < 2", units,
                "Fig. 14-15"};
  rs.scalars.push_back({"correlation", "contact_pre", cp.ok ? cp.value : NAN, ct});
  rs.scalars.push_back({"correlation", "contact_post", cq.ok ? cq.value : NAN, ct});
  return rs;
}

}  // namespace grangas::measure
