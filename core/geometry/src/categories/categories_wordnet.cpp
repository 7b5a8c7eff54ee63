// Functional similarity of categories through WordNet's noun hierarchy.
#include <algorithm>
#include <cstdlib>
#include <map>
#include <mutex>
#include <queue>
#include <set>

#include <wn.h>

#include "gopla/geometry/categories.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::geometry {

namespace {

// The WordNet C library keeps global state: one caller at a time.
std::mutex& wordnet_mutex() {
  static std::mutex m;
  return m;
}

void ensure_wordnet() {
  static bool ready = false;
  if (ready) return;
  if (std::getenv("WNSEARCHDIR") == nullptr) ::setenv("WNSEARCHDIR", GOPLA_WORDNET_DICT, 0);
  if (::wninit() != 0) {
    throw Error(std::string("cannot open the WordNet database (WNSEARCHDIR=") + std::getenv("WNSEARCHDIR") +
                "); install wordnet-base");
  }
  ready = true;
}

// Hypernyms (including instance hypernyms) of a noun synset, memoised.
const std::vector<long>& hypernyms(long offset) {
  static std::map<long, std::vector<long>> cache;
  auto it = cache.find(offset);
  if (it != cache.end()) return it->second;
  std::vector<long> up;
  char empty[] = "";
  if (SynsetPtr s = ::read_synset(NOUN, offset, empty)) {
    for (int i = 0; i < s->ptrcount; ++i) {
      if ((s->ptrtyp[i] == HYPERPTR || s->ptrtyp[i] == INSTANCE) && s->ppos[i] == NOUN)
        up.push_back(s->ptroff[i]);
    }
    ::free_synset(s);
  }
  return cache.emplace(offset, std::move(up)).first->second;
}

// Longest hypernym path from the synset to a root (NLTK's max_depth).
int max_depth(long offset) {
  static std::map<long, int> cache;
  if (auto it = cache.find(offset); it != cache.end()) return it->second;
  int depth = 0;
  for (long h : hypernyms(offset)) depth = std::max(depth, max_depth(h) + 1);
  cache[offset] = depth;
  return depth;
}

// Every ancestor (and the synset itself) with its shortest distance.
std::map<long, int> ancestors(long offset) {
  std::map<long, int> dist{{offset, 0}};
  std::queue<long> todo;
  todo.push(offset);
  while (!todo.empty()) {
    const long s = todo.front();
    todo.pop();
    for (long h : hypernyms(s)) {
      if (dist.emplace(h, dist[s] + 1).second) todo.push(h);
    }
  }
  return dist;
}

long sense_offset(const std::string& sense) {
  // "lemma.n.NN"
  const auto n = sense.rfind(".n.");
  if (n == std::string::npos || n == 0)
    throw InputError("WordNet sense '" + sense + "' is not of the form lemma.n.NN");
  std::string lemma = sense.substr(0, n);
  const int number = std::atoi(sense.c_str() + n + 3);
  if (number <= 0) throw InputError("WordNet sense '" + sense + "' has no sense number");
  SynsetPtr s = ::findtheinfo_ds(lemma.data(), NOUN, HYPERPTR, number);
  if (s == nullptr) throw InputError("WordNet has no noun sense '" + sense + "'");
  const long offset = s->hereiam;
  ::free_syns(s);
  return offset;
}

}  // namespace

double wordnet_similarity(const std::string& sense_a, const std::string& sense_b) {
  std::lock_guard<std::mutex> lock(wordnet_mutex());
  ensure_wordnet();
  const long a = sense_offset(sense_a);
  const long b = sense_offset(sense_b);
  if (a == b) return 1.0;
  const auto up_a = ancestors(a);
  const auto up_b = ancestors(b);
  // Wu–Palmer with the deepest common subsumer: 2·d(lcs) / (len(a) + len(b)),
  // len(x) = distance from x to the subsumer + d(lcs), d = max depth + 1.
  double best = 0;
  for (const auto& [synset, da] : up_a) {
    auto it = up_b.find(synset);
    if (it == up_b.end()) continue;
    const double depth = max_depth(synset) + 1.0;
    best = std::max(best, 2.0 * depth / (da + it->second + 2.0 * depth));
  }
  return best;
}

double functional_similarity(const CategoryTable& table, const std::string& a, const std::string& b) {
  const Category* ca = table.resolve(a);
  const Category* cb = table.resolve(b);
  if (ca == nullptr || cb == nullptr) {
    throw InputError("unknown category '" + (ca == nullptr ? a : b) + "'");
  }
  if (ca == cb) return 1.0;
  static std::mutex cache_mutex;
  static std::map<std::pair<std::string, std::string>, double> cache;
  const auto key = std::minmax(ca->wordnet, cb->wordnet);
  {
    std::lock_guard<std::mutex> lock(cache_mutex);
    if (auto it = cache.find({key.first, key.second}); it != cache.end()) return it->second;
  }
  const double s = wordnet_similarity(ca->wordnet, cb->wordnet);
  std::lock_guard<std::mutex> lock(cache_mutex);
  cache[{key.first, key.second}] = s;
  return s;
}

std::vector<std::pair<std::string, double>> similar_categories(const CategoryTable& table,
                                                               const std::string& name, double threshold) {
  std::vector<std::pair<std::string, double>> out;
  const Category* self = table.resolve(name);
  if (self == nullptr) throw InputError("unknown category '" + name + "'");
  for (const auto& other : table.names()) {
    if (other == self->name) continue;
    const double s = functional_similarity(table, self->name, other);
    if (s >= threshold) out.emplace_back(other, s);
  }
  std::stable_sort(out.begin(), out.end(), [](const auto& x, const auto& y) { return x.second > y.second; });
  return out;
}

}  // namespace gopla::geometry
