#pragma once
// Reading a fuzzer's bytes as values: raw bit patterns (every NaN payload, signalling NaNs,
// subnormals, infinities), a table of special values, or values near a nominal one. An
// exhausted input reads as zeros, so every byte string is a valid test case.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

namespace impctl::fuzz {

class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool empty() const { return pos_ >= size_; }
  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  double raw_double() {
    std::uint8_t b[8] = {};
    for (auto& x : b) x = byte();
    double v;
    std::memcpy(&v, b, sizeof v);
    return v;
  }
  /// one value: kind 0 raw bits, 1 a special value, 2 near `nominal` (+- scale), 3 `nominal`
  double value(double nominal, double scale) {
    static const double specials[] = {std::numeric_limits<double>::quiet_NaN(),
                                      std::numeric_limits<double>::signaling_NaN(),
                                      std::numeric_limits<double>::infinity(),
                                      -std::numeric_limits<double>::infinity(),
                                      std::numeric_limits<double>::max(),
                                      -std::numeric_limits<double>::max(),
                                      std::numeric_limits<double>::denorm_min(),
                                      -std::numeric_limits<double>::denorm_min(),
                                      std::numeric_limits<double>::min(),
                                      1e300,
                                      -1e300,
                                      0.0,
                                      -0.0,
                                      1e-300};
    switch (byte() % 4) {
      case 0: return raw_double();
      case 1: return specials[byte() % (sizeof specials / sizeof specials[0])];
      case 2: return nominal + scale * (static_cast<double>(static_cast<std::int8_t>(byte())) / 128.0);
      default: return nominal;
    }
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace impctl::fuzz
