#pragma once
// Reads a CSV file written by the program into columns, for the tests.
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace shearbox::test {

struct CsvTable {
  std::vector<std::string> header;
  std::map<std::string, std::vector<std::string>> text;
  std::size_t rows = 0;

  explicit CsvTable(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open " + path);
    std::string line;
    std::getline(in, line);
    header = split(line);
    while (std::getline(in, line)) {
      const auto cells = split(line);
      if (cells.size() != header.size()) throw std::runtime_error("ragged row in " + path);
      for (std::size_t c = 0; c < cells.size(); ++c) text[header[c]].push_back(cells[c]);
      ++rows;
    }
  }
  std::vector<double> numbers(const std::string& column) const {
    std::vector<double> out;
    for (const std::string& s : text.at(column)) out.push_back(std::stod(s));
    return out;
  }
  static std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
    return out;
  }
};

}  // namespace shearbox::test
