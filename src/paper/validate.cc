// Method §7: the paper's claims as numbers (C1–C7) and the plant check (P0).
#include "paper/validate.h"

#include <algorithm>
#include <stdexcept>

#include "io/json.h"
#include "io/text.h"
#include "util/format.h"

namespace rfpt {
namespace {

struct Pair {
  const char* controller;
  bool disturbed;
};
// The order EvaluateClaims reads them in.
constexpr Pair kRuns[] = {{"rfpt-maidcr", false}, {"rfpt-maidcr", true},
                          {"ct", false},          {"maidcr", false},
                          {"maidcr", true},       {"aidcr", false},
                          {"aidcr", true}};

// A claim about runs that diverged cannot hold.
std::string Diverged(std::initializer_list<const EpisodeResult*> runs) {
  std::string out;
  for (const EpisodeResult* r : runs) {
    if (r->diverged_at) {
      out += (out.empty() ? "" : "; ") + r->controller + "/" + r->scenario +
             " diverged at t = " + Short(*r->diverged_at, 3) + " s";
    }
  }
  return out;
}

}  // namespace

std::vector<RunSpec> ValidationRuns(const Scenario& nominal,
                                    const Scenario& disturbed) {
  std::vector<RunSpec> specs;
  for (const Pair& p : kRuns)
    specs.push_back({p.controller, p.disturbed ? &disturbed : &nominal, {}});
  return specs;
}

std::vector<ClaimCheck> EvaluateClaims(
    const std::vector<EpisodeResult>& results,
    std::span<const PlantCheckResult> p0, double p0_duration,
    double initial_theta_err) {
  if (results.size() != std::size(kRuns)) {
    throw std::logic_error(
        "validate: expected the results of ValidationRuns, in order");
  }
  const EpisodeResult& sym_n = results[0];
  const EpisodeResult& sym_d = results[1];
  const EpisodeResult& ct_n = results[2];
  const EpisodeResult& m_n = results[3];
  const EpisodeResult& m_d = results[4];
  const EpisodeResult& a_n = results[5];
  const EpisodeResult& a_d = results[6];
  // The plant's units of position and acceleration ("m", "rad").
  const std::string m = " " + sym_n.position_unit;
  const std::string ms2 = m + "/s²";

  std::vector<ClaimCheck> checks;
  {
    // One row for the plant's own check, its parts joined.
    ClaimCheck c{"P0", "", "", "", "", AllPass(p0)};
    for (const PlantCheckResult& part : p0) {
      const char* sep = c.check.empty() ? "" : "; ";
      if (c.paper.find(part.reference) == std::string::npos)
        c.paper += (c.paper.empty() ? "" : ", ") + part.reference;
      c.check += sep + part.claim;
      const std::string unit = part.unit.empty() ? "" : " " + part.unit;
      c.measured +=
          sep + part.quantity + " = " + Short(part.max_error, 3) + unit +
          (part.at_time > 0 ? " over " + Short(p0_duration, 3) + " s" : "") +
          (part.finite ? "" : " (non-finite)");
      c.threshold += sep + std::string("≤ ") + Short(part.tolerance, 3) + unit;
    }
    checks.push_back(c);
  }
  auto add = [&](ClaimCheck c,
                 std::initializer_list<const EpisodeResult*> runs) {
    const std::string div = Diverged(runs);
    if (!div.empty()) {
      c.measured = div;
      c.pass = false;
    }
    checks.push_back(c);
  };
  {
    const double ratio = sym_n.metrics.rms_e / ct_n.metrics.rms_e;
    add({"C1", "Fig. 1", "rfpt-maidcr tracks precisely (nominal)",
         "rms_e = " + Short(sym_n.metrics.rms_e, 3) + m + "; ct " +
             Short(ct_n.metrics.rms_e, 3) + m + "; ratio " + Short(ratio, 3),
         "rms_e < 1e-3 m and ratio ≤ 0.2",
         sym_n.metrics.rms_e < 1e-3 && ratio <= 0.2},
        {&sym_n, &ct_n});
  }
  {
    add({"C2", "Fig. 2", "rfpt-maidcr learns Θ (nominal)",
         "theta_err = " + Short(sym_n.metrics.theta_err, 3) + " (initial " +
             Short(initial_theta_err, 3) + ")",
         "≤ 0.5 × initial", sym_n.metrics.theta_err <= 0.5 * initial_theta_err},
        {&sym_n});
  }
  {
    const double ratio =
        sym_n.metrics.rms_def_late / sym_n.metrics.rms_def_early;
    add({"C3", "Fig. 3", "RFPT's deformation fades as Θ̂ improves (nominal)",
         "rms_def early " + Short(sym_n.metrics.rms_def_early, 3) + ", late " +
             Short(sym_n.metrics.rms_def_late, 3) + ms2 + "; ratio " +
             Short(ratio, 3),
         "late ≤ 0.25 × early", ratio <= 0.25},
        {&sym_n});
  }
  {
    const double ratio = m_n.metrics.rms_e_early / sym_n.metrics.rms_e_early;
    add({"C4", "Figs. 4–5",
         "maidcr alone is worse early, then improves (nominal)",
         "maidcr early " + Short(m_n.metrics.rms_e_early, 3) + m + ", late " +
             Short(m_n.metrics.rms_e_late, 3) + m + "; rfpt-maidcr early " +
             Short(sym_n.metrics.rms_e_early, 3) + m + "; ratio " +
             Short(ratio, 3),
         "ratio ≥ 5 and late < early",
         ratio >= 5 && m_n.metrics.rms_e_late < m_n.metrics.rms_e_early},
        {&m_n, &sym_n});
  }
  {
    const double ratio = m_d.metrics.rms_e_window / m_n.metrics.rms_e_window;
    add({"C5", "Figs. 6–8", "the disturbance hurts maidcr and its Θ̂",
         "window rms_e disturbed " + Short(m_d.metrics.rms_e_window, 3) +
             " / nominal " + Short(m_n.metrics.rms_e_window, 3) + " = " +
             Short(ratio, 3) + "; theta_err " +
             Short(m_d.metrics.theta_err, 3) + " vs " +
             Short(m_n.metrics.theta_err, 3),
         "ratio ≥ 2; disturbed theta_err > nominal",
         ratio >= 2 && m_d.metrics.theta_err > m_n.metrics.theta_err},
        {&m_d, &m_n});
  }
  {
    const double ratio =
        sym_d.metrics.rms_e_window / sym_n.metrics.rms_e_window;
    add({"C6", "Figs. 9–11", "rfpt-maidcr keeps tracking under the disturbance",
         "window rms_e disturbed " + Short(sym_d.metrics.rms_e_window, 3) +
             " / nominal " + Short(sym_n.metrics.rms_e_window, 3) + " = " +
             Short(ratio, 3) + "; theta_err " +
             Short(sym_d.metrics.theta_err, 3) + " vs " +
             Short(sym_n.metrics.theta_err, 3),
         "ratio ≤ 1.25; disturbed theta_err > nominal",
         ratio <= 1.25 && sym_d.metrics.theta_err > sym_n.metrics.theta_err},
        {&sym_d, &sym_n});
  }
  {
    const double ratio_a = a_d.metrics.rms_e_window / a_n.metrics.rms_e_window;
    const double ratio_s =
        sym_d.metrics.rms_e_window / a_d.metrics.rms_e_window;
    add({"C7", "Conclusions",
         "aidcr suffers from the disturbance, rfpt-maidcr does not",
         "aidcr window disturbed/nominal = " + Short(ratio_a, 3) +
             "; rfpt-maidcr/aidcr disturbed = " + Short(ratio_s, 3),
         "≥ 1.5; ≤ 0.25", ratio_a >= 1.5 && ratio_s <= 0.25},
        {&a_d, &a_n, &sym_d});
  }
  return checks;
}

std::string ValidationJson(const std::vector<ClaimCheck>& checks) {
  JsonWriter w;
  const bool all = std::all_of(checks.begin(), checks.end(),
                               [](const ClaimCheck& c) { return c.pass; });
  w.BeginObject().Key("all_pass").Value(all).Key("checks").BeginArray();
  for (const ClaimCheck& c : checks) {
    w.BeginObject();
    w.Key("id").Value(c.id).Key("paper").Value(c.paper).Key("check").Value(
        c.check);
    w.Key("measured")
        .Value(c.measured)
        .Key("threshold")
        .Value(c.threshold)
        .Key("pass")
        .Value(c.pass);
    w.EndObject();
  }
  w.EndArray().EndObject();
  return w.str();
}

std::string ValidationTable(const std::vector<ClaimCheck>& checks,
                            bool markdown) {
  std::string out;
  if (markdown) {
    out +=
        "| id | paper | check | measured | threshold | result "
        "|\n|---|---|---|---|---|---|\n";
    for (const ClaimCheck& c : checks) {
      out += "| " + c.id + " | " + MarkdownCell(c.paper) + " | " +
             MarkdownCell(c.check) + " | " + MarkdownCell(c.measured) + " | " +
             MarkdownCell(c.threshold) + " | " + (c.pass ? "pass" : "FAIL") +
             " |\n";
    }
    return out;
  }
  for (const ClaimCheck& c : checks) {
    out += PadRight(c.id, 4) + PadRight(c.pass ? "pass" : "FAIL", 6) +
           PadRight(c.paper, 13) + c.check + "\n";
    out += std::string(23, ' ') + "measured:  " + c.measured + "\n";
    out += std::string(23, ' ') + "threshold: " + c.threshold + "\n";
  }
  return out;
}

}  // namespace rfpt
