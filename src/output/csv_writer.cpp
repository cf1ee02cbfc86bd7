#include "output/csv_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "output/number_text.hpp"

namespace shearbox {
namespace {

[[noreturn]] void os_error(const std::filesystem::path& path, std::string_view what, int error) {
  throw std::runtime_error(
      fmt::format("{}: {}: {}", path.string(), what, std::strerror(error)));
}

bool plain(std::string_view s) { return s.find_first_of(",\"\n\r") == std::string_view::npos; }

std::string show(const CsvValue& v) {
  if (const double* d = std::get_if<double>(&v)) return fmt::format("{}", *d);
  if (const std::int64_t* i = std::get_if<std::int64_t>(&v)) return fmt::format("{}", *i);
  return fmt::format("'{}'", std::get<std::string>(v));
}

}  // namespace

std::string format_csv_header(std::span<const std::string> columns, std::string_view file) {
  if (columns.empty()) throw std::runtime_error(fmt::format("{}: no columns", file));
  std::string line;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c].empty() || !plain(columns[c]))
      throw std::runtime_error(fmt::format("{}: column {} has an invalid name '{}'", file, c, columns[c]));
    if (c) line += ',';
    line += columns[c];
  }
  line += '\n';
  return line;
}

std::string format_csv_row(std::span<const CsvValue> values, std::span<const std::string> columns,
                           std::string_view file) {
  std::string line;
  append_csv_row(line, values, columns, file);
  return line;
}

void append_csv_row(std::string& text, std::span<const CsvValue> values, std::span<const std::string> columns,
                    std::string_view file) {
  if (values.size() < columns.size())
    throw std::runtime_error(fmt::format("{}: row has {} values for {} columns: column '{}' has no value",
                                         file, values.size(), columns.size(), columns[values.size()]));
  if (values.size() > columns.size())
    throw std::runtime_error(fmt::format("{}: row has {} values for {} columns: extra value {}", file,
                                         values.size(), columns.size(), show(values[columns.size()])));
  const std::size_t start = text.size();
  auto refuse = [&](std::string message) {
    text.resize(start);  // the text stays whole rows
    throw std::runtime_error(std::move(message));
  };
  for (std::size_t c = 0; c < values.size(); ++c) {
    if (c) text += ',';
    const CsvValue& v = values[c];
    if (const double* d = std::get_if<double>(&v)) {
      if (!std::isfinite(*d)) refuse(fmt::format("{}: column '{}': value {} is not finite", file, columns[c], *d));
      append_number(text, *d);
    } else if (const std::int64_t* i = std::get_if<std::int64_t>(&v)) {
      append_number(text, *i);
    } else {
      const std::string& s = std::get<std::string>(v);
      if (!plain(s))
        refuse(fmt::format("{}: column '{}': value '{}' holds a comma, quote or line break", file, columns[c], s));
      text += s;
    }
  }
  text += '\n';
}

CsvWriter::CsvWriter(std::filesystem::path path, std::vector<std::string> columns, CsvMode mode)
    : path_(std::move(path)), columns_(std::move(columns)) {
  const std::string header = format_csv_header(columns_, path_.string());

  bool fresh = true;
  if (mode == CsvMode::append) {
    std::ifstream in(path_, std::ios::binary);
    if (in) {
      const std::string old{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
      const std::size_t header_end = old.find('\n');
      if (header_end != std::string::npos) {
        if (std::string_view(old).substr(0, header_end + 1) != header)
          throw std::runtime_error(fmt::format("{}: cannot append: header is '{}', expected '{}'",
                                               path_.string(), old.substr(0, header_end),
                                               header.substr(0, header.size() - 1)));
        fresh = false;
        const std::size_t keep = old.rfind('\n') + 1;
        fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
        if (fd_ < 0) os_error(path_, "cannot open for appending", errno);
        if (keep != old.size() && ::ftruncate(fd_, static_cast<off_t>(keep)) != 0) {
          const int error = errno;
          ::close(fd_);
          fd_ = -1;
          os_error(path_, "cannot cut the incomplete last line", error);
        }
      }
    }
  }
  if (fresh) {
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0) os_error(path_, "cannot create", errno);
    write_line(header);
  }
}

CsvWriter::~CsvWriter() {
  if (fd_ >= 0) ::close(fd_);
}

CsvWriter::CsvWriter(CsvWriter&& other) noexcept
    : path_(std::move(other.path_)), columns_(std::move(other.columns_)), fd_(std::exchange(other.fd_, -1)) {}

CsvWriter& CsvWriter::operator=(CsvWriter&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    path_ = std::move(other.path_);
    columns_ = std::move(other.columns_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

void CsvWriter::row(std::initializer_list<CsvValue> values) {
  write_line(format_csv_row(std::span<const CsvValue>(values.begin(), values.size()), columns_,
                            path_.string()));
}

void CsvWriter::row(const std::vector<CsvValue>& values) {
  write_line(format_csv_row(values, columns_, path_.string()));
}

void CsvWriter::write_line(std::string_view line) {
  if (fd_ < 0) throw std::runtime_error(fmt::format("{}: writer is closed", path_.string()));
  // Unbuffered on purpose: once row() returns, the row belongs to the OS and survives a kill.
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      os_error(path_, "write failed", errno);
    }
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace shearbox
