#pragma once
// CSV files of docs/outputs.md: one header line, comma separators, doubles in the fewest digits
// that read back bit-identical, and never a NaN or infinity: a value that cannot be
// written is an error at the moment it is produced, not a silent hole found in the report.
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace shearbox {

using CsvValue = std::variant<double, std::int64_t, std::string>;

// One line, '\n' included. Throws std::runtime_error naming `file`, the column and the value
// when the count differs from the columns, a double is not finite, or a string holds a
// separator, quote or line break (the files are never quoted).
std::string format_csv_row(std::span<const CsvValue> values, std::span<const std::string> columns,
                           std::string_view file);
// The same line appended to `text`, which is left as it was when the row is refused.
void append_csv_row(std::string& text, std::span<const CsvValue> values, std::span<const std::string> columns,
                    std::string_view file);
std::string format_csv_header(std::span<const std::string> columns, std::string_view file);

enum class CsvMode {
  create,  // start the file afresh with the header
  append,  // resume: the header must equal the columns; an incomplete last line is cut off.
           // A missing file, or one without a complete line, is started afresh.
};

// A file written row by row, each row in one write and handed to the OS at once, so that a run
// that is killed leaves only complete rows (and append mode repairs a line cut by a crash).
class CsvWriter {
 public:
  CsvWriter(std::filesystem::path path, std::vector<std::string> columns,
            CsvMode mode = CsvMode::create);
  ~CsvWriter();
  CsvWriter(CsvWriter&& other) noexcept;
  CsvWriter& operator=(CsvWriter&& other) noexcept;
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  void row(std::initializer_list<CsvValue> values);
  void row(const std::vector<CsvValue>& values);

  const std::filesystem::path& path() const { return path_; }
  const std::vector<std::string>& columns() const { return columns_; }

 private:
  void write_line(std::string_view line);

  std::filesystem::path path_;
  std::vector<std::string> columns_;
  int fd_ = -1;
};

}  // namespace shearbox
