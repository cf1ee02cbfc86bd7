#pragma once
// Little binary streams for checkpoints (docs/checkpoints.md): values are written as their bytes
// in the machine's order (a checkpoint is read back by the same build on the same machine), so a
// double comes back bit-identical. ByteReader throws std::runtime_error when the data ends early.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace shearbox {

class ByteWriter {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>, "plain values only; callers avoid padded structs");
    const auto* p = reinterpret_cast<const char*>(&v);
    data_.append(p, sizeof(T));
  }
  void put(bool v) { put(std::uint8_t(v ? 1 : 0)); }
  void put(const std::string& s) {
    put(std::uint64_t(s.size()));
    data_.append(s);
  }
  // Vectors of plain values (no padding: doubles, integers, structs of doubles).
  template <class T, class Allocator>
  void put_vector(const std::vector<T, Allocator>& v) {
    put(std::uint64_t(v.size()));
    for (const T& x : v) put(x);
  }
  const std::string& data() const { return data_; }
  std::string take() { return std::move(data_); }

 private:
  std::string data_;
};

class ByteReader {
 public:
  explicit ByteReader(std::string_view data) : data_(data) {}
  template <class T>
  T get() {
    T v{};
    need(sizeof(T));
    std::memcpy(&v, data_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  bool get_bool() { return get<std::uint8_t>() != 0; }
  std::string get_string() {
    const auto n = std::size_t(get<std::uint64_t>());
    need(n);
    std::string s(data_.substr(at_, n));
    at_ += n;
    return s;
  }
  template <class T>
  std::vector<T> get_vector() {
    std::vector<T> v;
    get_vector(v);
    return v;
  }
  // Into a vector of any allocator, replacing what it held.
  template <class T, class Allocator>
  void get_vector(std::vector<T, Allocator>& v) {
    const auto n = std::size_t(get<std::uint64_t>());
    if (n > (data_.size() - at_)) throw std::runtime_error("checkpoint payload ends early (a vector's length is too large)");
    v.resize(n);
    for (T& x : v) x = get<T>();
  }
  bool done() const { return at_ == data_.size(); }

 private:
  void need(std::size_t n) const {
    if (data_.size() - at_ < n) throw std::runtime_error("checkpoint payload ends early");
  }
  std::string_view data_;
  std::size_t at_ = 0;
};

}  // namespace shearbox
