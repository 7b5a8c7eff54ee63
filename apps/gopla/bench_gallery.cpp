#include "bench_gallery.hpp"
#include "plan_text.hpp"

#include <sstream>

#include "output_files.hpp"

#include <algorithm>
#include <fstream>
#include <map>

#include <fmt/format.h>

#include "gopla/evaluation/ground_truth.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/place/placer.hpp"
#include "place_report.hpp"

namespace gopla::app {

namespace {

// Larger is worse.
double severity(const evaluation::CaseOutcome& o) {
  if (o.status == "error") return 5;
  if (!o.placed()) return 4;
  double worst_angle = 0;
  for (const evaluation::PlanCheck& c : o.verdict.plans)
    worst_angle = std::max(worst_angle, c.angle_error_deg);
  const double angle = std::min(worst_angle, 180.0) / 1000.0;  // orders within a class
  if (!o.accurate() && !o.plausible()) return 3 + angle;
  if (!o.plausible()) return 2 + angle;
  return 1 + angle;
}

std::string plan_text(const Plan& p, const std::map<int, std::string>& classes) {
  const auto it = classes.find(p.anchor_id);
  return app::plan_text(p, it != classes.end() ? it->second : std::string());
}

std::vector<std::string> footer_of(const evaluation::BenchCase& c, const evaluation::CaseOutcome& o,
                                   const std::map<int, std::string>& classes) {
  std::string truth = "truth:";
  for (const Plan& p : c.plans) (truth += ' ') += plan_text(p, classes) + ";";
  std::vector<std::string> lines{truth};
  if (!o.placed()) {
    lines.push_back("FAIL: " + o.status + (o.note.empty() ? "" : " - " + o.note.substr(0, 90)));
    return lines;
  }
  for (const evaluation::PlanCheck& check : o.verdict.plans) {
    if (check.holds) continue;
    lines.push_back(fmt::format("FAIL PA: {} - {} (angle off {:.0f} deg, gap {:.2f} m)",
                                plan_text(check.plan, classes), check.why, check.angle_error_deg, check.gap));
  }
  if (!o.verdict.plausible()) {
    std::string hit;
    for (const int id : o.verdict.plausibility.colliding) {
      const auto it = classes.find(id);
      hit += fmt::format(" {}{}", id == 0 ? "unlabelled points" : std::to_string(id),
                         it != classes.end() ? " (" + it->second + ")" : std::string());
    }
    lines.push_back("FAIL PP: " + o.verdict.plausibility.why + (hit.empty() ? "" : " with" + hit));
  }
  return lines;
}

std::string file_name(const std::string& case_id) {
  std::string out = case_id;
  std::replace(out.begin(), out.end(), '/', '_');
  return out + ".png";
}

}  // namespace

std::size_t write_bench_gallery(const std::vector<evaluation::BenchCase>& cases,
                                const std::vector<evaluation::PipelineRun>& runs,
                                const std::filesystem::path& directory, std::size_t per_pipeline) {
  std::filesystem::create_directories(directory);
  std::ostringstream index;  // written whole at the end
  index << "# Worst cases\n\nMade by `gopla bench --gallery`: each picture is the case placed again, "
           "drawn like `gopla place --viz`, with the ground truth and the failed checks at the bottom.\n";
  std::size_t written = 0;
  for (const evaluation::PipelineRun& run : runs) {
    std::vector<std::size_t> failures;
    for (std::size_t i = 0; i < run.outcomes.size(); ++i)
      if (!run.outcomes[i].success()) failures.push_back(i);
    std::stable_sort(failures.begin(), failures.end(), [&](std::size_t a, std::size_t b) {
      return severity(run.outcomes[a]) > severity(run.outcomes[b]);
    });
    if (failures.size() > per_pipeline) failures.resize(per_pipeline);
    index << "\n## " << run.name << "\n\n";
    if (failures.empty()) {
      index << "No failure.\n";
      continue;
    }
    const std::filesystem::path folder = directory / run.name;
    std::filesystem::create_directories(folder);
    Placer placer(run.file);
    for (const std::size_t i : failures) {
      const evaluation::CaseOutcome& o = run.outcomes[i];
      const std::string name = file_name(o.case_id);
      index << fmt::format("- `{}` {}: \"{}\" -> [{}]({}/{})\n", o.case_id, o.failure(), cases[i].instruction,
                           name, run.name, name);
      try {
        const PlaceResult result = placer.place(cases[i].request());
        // The verdict's ids are the truth's: on a real frame the labels' class
        // names, not a label-free detector's (whose ids number its segments).
        std::map<int, std::string> classes;
        if (!cases[i].layout) {
          classes = evaluation::GroundTruth::for_case(cases[i]).object_classes();
        } else if (result.detections != nullptr) {
          for (const Detection& d : result.detections->items) classes[d.id] = d.class_name;
        }
        write_atomically(folder / name, [&](const std::filesystem::path& temporary) {
          write_placement_image(result, temporary, footer_of(cases[i], o, classes));
        });
        ++written;
      } catch (const std::exception& e) {
        index << "  (no picture: " << e.what() << ")\n";
      }
    }
  }
  write_text_atomically(directory / "index.md", index.str());
  return written;
}

}  // namespace gopla::app
