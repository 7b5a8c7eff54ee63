#include "object_info.hpp"

#include <cctype>
#include <filesystem>

#include "gopla/kernel/error.hpp"
#include "gopla/placement/object_source.hpp"
#include "gopla/types/mesh.hpp"

namespace gopla::plugins::rule_based {

namespace fs = std::filesystem;

namespace {

// "mug_03" -> "mug", "wine-glass2" -> "wine glass"
std::string strip_numbering(std::string s) {
  while (!s.empty() &&
         (std::isdigit(static_cast<unsigned char>(s.back())) != 0 || s.back() == '_' || s.back() == '-')) {
    s.pop_back();
  }
  for (char& c : s) c = c == '-' ? ' ' : c;
  return s;
}

}  // namespace

std::string object_category(const Request& request, const Lexicon& lexicon) {
  if (request.object_model && !request.object_model->category.empty()) {
    return lexicon.canonical(request.object_model->category);
  }
  if (request.object.empty()) return "";
  const std::string direct = lexicon.canonical(request.object);
  if (lexicon.known(direct)) return direct;
  const fs::path p(request.object);
  for (const std::string& part : {p.parent_path().filename().string(), strip_numbering(p.stem().string())}) {
    if (part.empty()) continue;
    const std::string c = lexicon.canonical(part);
    if (lexicon.known(c)) return c;
  }
  return "";
}

Eigen::Vector2d object_planar_size(const Request& request, const std::string& category,
                                   const Lexicon& lexicon) {
  if (request.object_model) return request.object_model->size().head<2>().cast<double>();
  if (const auto* c = lexicon.category(category))
    return ((c->size_min + c->size_max) / 2).head<2>().cast<double>();
  // A mesh file of no known category: read it (cached for the other stages).
  std::error_code ec;
  if (!request.object.empty() && fs::is_regular_file(request.object, ec)) {
    try {
      return placement::object_model_for(request)->size().head<2>().cast<double>();
    } catch (const InputError&) {
      // unreadable here; the planner reports it with its own message
    }
  }
  return {0.1, 0.1};
}

}  // namespace gopla::plugins::rule_based
