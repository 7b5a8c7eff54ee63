#include "gopla/evaluation/report.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace gopla::evaluation {

Interval wilson_interval(std::size_t successes, std::size_t n, double z) {
  if (n == 0) return {0, 100};
  const double total = static_cast<double>(n);
  const double p = static_cast<double>(successes) / total;
  const double z2 = z * z;
  const double centre = (p + z2 / (2 * total)) / (1 + z2 / total);
  const double half = z / (1 + z2 / total) * std::sqrt(p * (1 - p) / total + z2 / (4 * total * total));
  return {100 * std::max(0.0, centre - half), 100 * std::min(1.0, centre + half)};
}

Rates rates_of(const std::vector<CaseOutcome>& outcomes, const std::string& split) {
  Rates r;
  for (const CaseOutcome& o : outcomes) {
    if (!split.empty() && o.split != split) continue;
    ++r.cases;
    r.placed += o.placed() ? 1 : 0;
    r.accurate += o.accurate() ? 1 : 0;
    r.plausible += o.plausible() ? 1 : 0;
    r.success += o.success() ? 1 : 0;
    r.errors += o.status == "error" ? 1 : 0;
    r.infeasible += (!o.placed() && o.status != "error") ? 1 : 0;
  }
  return r;
}

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const double rank = std::clamp(p, 0.0, 100.0) / 100.0 * double(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (rank - double(lo)) * (values[hi] - values[lo]);
}

std::vector<StageLatency> latency_of(const std::vector<CaseOutcome>& outcomes) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<double>> samples;
  std::vector<double> totals;
  for (const CaseOutcome& o : outcomes) {
    if (o.status == "error" && o.stage_ms.empty()) continue;
    for (const auto& [stage, ms] : o.stage_ms) {
      if (!samples.count(stage)) order.push_back(stage);
      samples[stage].push_back(ms);
    }
    totals.push_back(o.total_ms);
  }
  std::vector<StageLatency> out;
  out.reserve(order.size() + 1);
  for (const std::string& stage : order)
    out.push_back(
        {stage, samples[stage].size(), percentile(samples[stage], 50), percentile(samples[stage], 90)});
  out.push_back({"total", totals.size(), percentile(totals, 50), percentile(totals, 90)});
  return out;
}

std::vector<std::pair<std::string, std::size_t>> failure_counts(const std::vector<CaseOutcome>& outcomes,
                                                                const std::string& split) {
  std::map<std::string, std::size_t> counts;
  for (const CaseOutcome& o : outcomes) {
    if ((!split.empty() && o.split != split) || o.success()) continue;
    std::string reason = o.failure();
    if (const auto colon = reason.rfind(": "); reason.rfind("plan ", 0) == 0 && colon != std::string::npos)
      reason = reason.substr(colon + 2);
    ++counts[reason];
  }
  std::vector<std::pair<std::string, std::size_t>> out(counts.begin(), counts.end());
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  return out;
}

namespace {

// The outcome that scores each real frame: its first case with a segmentation
// (the runner scores recognition with it).
std::vector<const CaseOutcome*> frame_scores(const std::vector<CaseOutcome>& outcomes,
                                             const std::string& split) {
  std::vector<const CaseOutcome*> out;
  std::set<std::string> seen;
  for (const CaseOutcome& o : outcomes)
    if (o.segmentation && (split.empty() || o.split == split) && seen.insert(o.scene).second)
      out.push_back(&o);
  return out;
}

// The splits, in their first appearance's order, with a scored frame.
std::vector<std::string> scored_splits(const std::vector<CaseOutcome>& outcomes) {
  std::vector<std::string> out;
  for (const CaseOutcome& o : outcomes)
    if (o.segmentation && std::find(out.begin(), out.end(), o.split) == out.end()) out.push_back(o.split);
  return out;
}

}  // namespace

SegmentationSummary segmentation_of(const std::vector<CaseOutcome>& outcomes, const std::string& split) {
  SegmentationSummary sum;
  for (const CaseOutcome* o : frame_scores(outcomes, split)) {
    const SegmentationScore& s = *o->segmentation;
    ++sum.frames;
    sum.precision += s.precision;
    sum.recall += s.recall;
    sum.f_measure += s.f_measure;
    sum.objects += static_cast<std::size_t>(s.objects);
    sum.found += static_cast<std::size_t>(s.found);
  }
  if (sum.frames > 0) {
    const auto n = static_cast<double>(sum.frames);
    sum.precision /= n;
    sum.recall /= n;
    sum.f_measure /= n;
  }
  return sum;
}

RecognitionSummary recognition_of(const std::vector<CaseOutcome>& outcomes, const std::string& split) {
  RecognitionSummary sum;
  for (const CaseOutcome* o : frame_scores(outcomes, split))
    if (o->recognition) sum.add(*o->recognition);
  return sum;
}

std::string recognition_markdown(const std::vector<PipelineRun>& runs) {
  std::string out;
  for (const PipelineRun& run : runs) {
    for (const std::string& split : scored_splits(run.outcomes)) {
      const RecognitionSummary r = recognition_of(run.outcomes, split);
      if (r.objects == 0) continue;
      out += fmt::format("| {} | {} | {} | {:.1f} | {:.1f} |", run.name, split, r.objects,
                         RecognitionSummary::percent(r.top1, r.objects),
                         RecognitionSummary::percent(r.top3, r.objects));
      std::string classes;
      for (const auto& [name, c] : r.per_class)
        classes += fmt::format("{}{} {}/{}", classes.empty() ? " " : ", ", name, c.top1, c.objects);
      out += classes + " |\n";
    }
  }
  if (out.empty()) return out;
  return "| pipeline | split | objects | top-1 % | top-3 % | top-1 per class "
         "|\n|---|---|---:|---:|---:|---|\n" +
         out;
}

ColourSummary colours_of(const std::vector<CaseOutcome>& outcomes, const std::string& split) {
  ColourSummary sum;
  for (const CaseOutcome* o : frame_scores(outcomes, split))
    if (o->colours) sum.add(*o->colours);
  return sum;
}

std::string colour_markdown(const std::vector<PipelineRun>& runs) {
  std::string out;
  for (const PipelineRun& run : runs) {
    const ColourSummary c = colours_of(run.outcomes);
    if (c.found == 0) continue;
    // The commonest wrong names, "main -> given × count", most frequent first.
    std::vector<std::tuple<std::size_t, std::string, std::string>> wrong;
    for (const auto& [truth, row] : c.confusion)
      for (const auto& [given, n] : row)
        if (given != truth) wrong.emplace_back(n, truth, given.empty() ? "(none)" : given);
    std::stable_sort(wrong.begin(), wrong.end(),
                     [](const auto& a, const auto& b) { return std::get<0>(a) > std::get<0>(b); });
    std::string confusions;
    for (std::size_t k = 0; k < std::min<std::size_t>(4, wrong.size()); ++k)
      confusions += fmt::format("{}{} → {} ×{}", k == 0 ? "" : ", ", std::get<1>(wrong[k]),
                                std::get<2>(wrong[k]), std::get<0>(wrong[k]));
    out += fmt::format("| {} | {}/{} | {:.1f} | {:.1f} | {} |\n", run.name, c.found, c.objects,
                       ColourSummary::percent(c.main, c.found), ColourSummary::percent(c.accepted, c.found),
                       confusions);
  }
  if (out.empty()) return out;
  return "| pipeline | objects found | main colour % | accepted % | commonest confusions |\n"
         "|---|---:|---:|---:|---|\n" +
         out;
}

std::string segmentation_markdown(const std::vector<PipelineRun>& runs) {
  std::string out;
  for (const PipelineRun& run : runs) {
    for (const std::string& split : scored_splits(run.outcomes)) {
      const SegmentationSummary s = segmentation_of(run.outcomes, split);
      if (s.frames == 0) continue;
      out += fmt::format("| {} | {} | {} | {:.3f} | {:.3f} | {:.3f} | {}/{} ({:.1f} %) |\n", run.name, split,
                         s.frames, s.precision, s.recall, s.f_measure, s.found, s.objects, s.found_percent());
    }
  }
  if (out.empty()) return out;
  return "| pipeline | split | frames | overlap P | overlap R | overlap F | found at IoU ≥ 0.5 |\n"
         "|---|---|---:|---:|---:|---:|---:|\n" +
         out;
}

std::string markdown_table(const std::vector<PipelineRun>& runs, const std::vector<std::string>& splits) {
  std::string head = "| pipeline |", rule = "|---|";
  for (const std::string& s : splits) {
    head += fmt::format(" {0} PA | {0} PP | {0} SR |", s);
    rule += "---:|---:|---:|";
  }
  std::string out = head + "\n" + rule + "\n";
  for (const PipelineRun& run : runs) {
    out += "| " + run.name + " |";
    for (const std::string& s : splits) {
      const Rates r = rates_of(run.outcomes, s);
      auto cell = [](double rate, const Interval& i) {
        return fmt::format(" {:.2f} ({:.0f}–{:.0f}) |", rate, i.low, i.high);
      };
      out += cell(r.pa(), r.pa_interval()) + cell(r.pp(), r.pp_interval()) + cell(r.sr(), r.sr_interval());
    }
    out += "\n";
  }
  return out;
}

namespace {

nlohmann::json interval_json(const Interval& i) {
  return nlohmann::json::array({i.low, i.high});
}

nlohmann::json rates_json(const Rates& r) {
  return {{"cases", r.cases},
          {"placed", r.placed},
          {"accurate", r.accurate},
          {"plausible", r.plausible},
          {"success", r.success},
          {"infeasible", r.infeasible},
          {"errors", r.errors},
          {"PA", r.pa()},
          {"PP", r.pp()},
          {"SR", r.sr()},
          {"PA_ci95", interval_json(r.pa_interval())},
          {"PP_ci95", interval_json(r.pp_interval())},
          {"SR_ci95", interval_json(r.sr_interval())}};
}

nlohmann::json segmentation_json(const SegmentationScore& s) {
  return {{"precision", s.precision}, {"recall", s.recall},       {"f_measure", s.f_measure},
          {"objects", s.objects},     {"predicted", s.predicted}, {"found", s.found}};
}

nlohmann::json plan_json(const Plan& p) {
  return {{"anchor_id", p.anchor_id}, {"relation", std::string(to_string(p.relation))}};
}

nlohmann::json outcome_json(const CaseOutcome& o) {
  nlohmann::json j = {{"id", o.case_id},        {"split", o.split},         {"status", o.status},
                      {"success", o.success()}, {"accurate", o.accurate()}, {"plausible", o.plausible()},
                      {"failure", o.failure()}};
  if (!o.note.empty()) j["note"] = o.note;
  nlohmann::json predicted = nlohmann::json::array();
  for (const Plan& p : o.predicted) predicted.push_back(plan_json(p));
  j["predicted"] = predicted;
  if (o.placed()) {
    nlohmann::json plans = nlohmann::json::array();
    for (const PlanCheck& c : o.verdict.plans) {
      nlohmann::json pc = plan_json(c.plan);
      pc["holds"] = c.holds;
      pc["angle_error_deg"] = c.angle_error_deg;
      pc["gap"] = c.gap;
      if (!c.why.empty()) pc["why"] = c.why;
      plans.push_back(pc);
    }
    j["plans"] = plans;
    j["colliding"] = o.verdict.plausibility.colliding;
    j["supported"] = o.verdict.plausibility.supported;
    j["pose"] = {{"x", o.verdict.pose.x()}, {"y", o.verdict.pose.y()}, {"yaw", o.verdict.pose.z()}};
    std::vector<double> T;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) T.push_back(o.T_camera_object(r, c));
    j["T_CO"] = T;
  }
  if (o.segmentation) j["segmentation"] = segmentation_json(*o.segmentation);
  if (o.recognition) {
    nlohmann::json objects = nlohmann::json::array();
    for (const RecognisedObject& r : o.recognition->objects) {
      nlohmann::json object = {
          {"id", r.id}, {"class", r.truth}, {"predicted", r.predicted}, {"top1", r.top1}, {"top3", r.top3}};
      if (r.segment != 0) {
        object["segment"] = r.segment;
        nlohmann::json guesses = nlohmann::json::array();
        for (const CategoryScore& g : r.guesses)
          guesses.push_back({{"class", g.category}, {"score", g.score}});
        object["guesses"] = guesses;
      }
      if (!r.descriptor.empty()) object["descriptor"] = r.descriptor;
      objects.push_back(std::move(object));
    }
    j["recognition"] = objects;
  }
  if (o.colours) {
    nlohmann::json objects = nlohmann::json::array();
    for (const NamedColour& n : o.colours->objects)
      objects.push_back({{"id", n.id},
                         {"colours", n.truth},
                         {"predicted", n.predicted},
                         {"found", n.found},
                         {"main", n.main},
                         {"accepted", n.accepted}});
    j["colours"] = objects;
  }
  nlohmann::json stages = nlohmann::json::object();
  for (const auto& [stage, ms] : o.stage_ms) stages[stage] = ms;
  j["stage_ms"] = stages;
  j["total_ms"] = o.total_ms;
  return j;
}

}  // namespace

nlohmann::json report_json(const std::vector<PipelineRun>& runs, const ReportInfo& info) {
  nlohmann::json pipelines = nlohmann::json::array();
  for (const PipelineRun& run : runs) {
    nlohmann::json rates = nlohmann::json::object();
    nlohmann::json failures = nlohmann::json::object();
    for (const std::string& s : info.splits) {
      rates[s] = rates_json(rates_of(run.outcomes, s));
      failures[s] = nlohmann::json::object();
      for (const auto& [reason, n] : failure_counts(run.outcomes, s)) failures[s][reason] = n;
    }
    nlohmann::json latency = nlohmann::json::array();
    for (const StageLatency& l : latency_of(run.outcomes))
      latency.push_back({{"stage", l.stage}, {"runs", l.runs}, {"p50", l.p50}, {"p90", l.p90}});
    nlohmann::json cases = nlohmann::json::array();
    for (const CaseOutcome& o : run.outcomes) cases.push_back(outcome_json(o));
    nlohmann::json entry = {{"name", run.name},      {"file", run.file.generic_string()},
                            {"rates", rates},        {"failures", failures},
                            {"latency_ms", latency}, {"cases", cases}};
    nlohmann::json segmentation = nlohmann::json::object(), recognition = nlohmann::json::object(),
                   colour_naming = nlohmann::json::object();
    for (const std::string& split : scored_splits(run.outcomes)) {
      if (const SegmentationSummary seg = segmentation_of(run.outcomes, split); seg.frames > 0) {
        segmentation[split] = {{"frames", seg.frames},
                               {"precision", seg.precision},
                               {"recall", seg.recall},
                               {"f_measure", seg.f_measure},
                               {"objects", seg.objects},
                               {"found", seg.found},
                               {"found_percent", seg.found_percent()}};
      }
      if (const RecognitionSummary rec = recognition_of(run.outcomes, split); rec.objects > 0) {
        nlohmann::json per_class = nlohmann::json::object();
        for (const auto& [name, c] : rec.per_class)
          per_class[name] = {{"objects", c.objects}, {"top1", c.top1}, {"top3", c.top3}};
        nlohmann::json confusion = nlohmann::json::object();
        for (const auto& [truth, row] : rec.confusion)
          for (const auto& [predicted, n] : row)
            confusion[truth][predicted.empty() ? "(not found)" : predicted] = n;
        recognition[split] = {{"objects", rec.objects},
                              {"top1", rec.top1},
                              {"top3", rec.top3},
                              {"top1_percent", RecognitionSummary::percent(rec.top1, rec.objects)},
                              {"top3_percent", RecognitionSummary::percent(rec.top3, rec.objects)},
                              {"per_class", per_class},
                              {"confusion", confusion}};
      }
      if (const ColourSummary col = colours_of(run.outcomes, split); col.objects > 0) {
        nlohmann::json confusion = nlohmann::json::object();
        for (const auto& [truth, row] : col.confusion)
          for (const auto& [predicted, n] : row)
            confusion[truth][predicted.empty() ? "(none)" : predicted] = n;
        colour_naming[split] = {{"objects", col.objects},
                                {"found", col.found},
                                {"main", col.main},
                                {"accepted", col.accepted},
                                {"main_percent", ColourSummary::percent(col.main, col.found)},
                                {"accepted_percent", ColourSummary::percent(col.accepted, col.found)},
                                {"confusion", confusion}};
      }
    }
    if (!segmentation.empty()) entry["segmentation"] = segmentation;
    if (!recognition.empty()) entry["recognition"] = recognition;
    if (!colour_naming.empty()) entry["colour_naming"] = colour_naming;
    pipelines.push_back(entry);
  }
  return {{"gopla_bench", 1},
          {"splits", info.splits},
          {"seeds", info.seeds},
          {"cases_requested", info.cases_requested},
          {"command", info.command},
          {"metrics",
           {{"PA",
             "every plan holds: direction within ±45° of the relation, footprints at most 0.20 m apart; "
             "on: centre over the anchor, base on its top (2 cm)"},
            {"PP",
             "no collision but with the receptacle, centre over the support (synthetic: exact meshes, "
             "0.5 mm contact tolerance; real: no object point within 1 cm of a non-table cloud point)"},
            {"SR", "PA and PP; infeasible answers and errors count as failures"},
            {"ci95", "*_ci95: the 95 % Wilson score interval of the rate, in percent"},
            {"definition", "docs/benchmark.md"}}},
          {"pipelines", pipelines}};
}

}  // namespace gopla::evaluation
