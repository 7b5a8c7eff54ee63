// A plain-text table with aligned columns for the `gopla dataset` reports:
// the first `left_columns` columns left-aligned (names, text), the others
// right-aligned (numbers).
#pragma once

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

namespace gopla::app {

class TextTable {
 public:
  explicit TextTable(std::vector<std::string> header, std::size_t left_columns = 1)
      : left_columns_(left_columns) {
    rows_.push_back(std::move(header));
  }

  void add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }

  // Every row on its own line, columns two spaces apart, a rule under the header.
  [[nodiscard]] std::string str(const std::string& indent = "  ") const {
    std::vector<std::size_t> width;
    for (const auto& row : rows_) {
      if (width.size() < row.size()) width.resize(row.size(), 0);
      for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
    }
    std::ostringstream out;
    for (std::size_t r = 0; r < rows_.size(); ++r) {
      std::string line = indent;
      for (std::size_t c = 0; c < rows_[r].size(); ++c) {
        const std::string& cell = rows_[r][c];
        const std::string pad(width[c] - cell.size(), ' ');
        if (c > 0) line += "  ";
        line += c < left_columns_ ? cell + pad : pad + cell;
      }
      line.erase(line.find_last_not_of(' ') + 1);
      out << line << '\n';
      if (r == 0) {
        std::size_t total = 0;
        for (std::size_t c = 0; c < width.size(); ++c) total += width[c] + (c > 0 ? 2 : 0);
        out << indent << std::string(total, '-') << '\n';
      }
    }
    return out.str();
  }

 private:
  std::size_t left_columns_ = 1;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace gopla::app
