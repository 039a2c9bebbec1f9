#include "planner/core/pcd_check.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "planner/core/input_file.h"

namespace vantage {
namespace {

constexpr std::size_t kMaxHeaderLines = 256;
constexpr std::size_t kMaxLineBytes = 4096;
constexpr std::size_t kMaxFields = 256;
constexpr int kMaxCount = 4096;  // PCL's largest descriptor (SHOT color) has 1353 values

std::vector<std::string> Tokens(const std::string& line) {
  std::istringstream s(line);
  std::vector<std::string> out;
  for (std::string t; s >> t;) out.push_back(t);
  return out;
}

// A whole non-negative decimal integer no larger than `max`, or nothing.
bool ParseCount(const std::string& text, std::uint64_t max, std::uint64_t& value) {
  if (text.empty() || text.size() > 20 ||
      !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return false;
  }
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
  if (errno != 0 || v > max) return false;
  value = v;
  return true;
}

// A number as PCL's ASCII reader takes it (nan and inf allowed; they are checked later).
bool IsNumber(const std::string& text) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

class HeaderParser {
 public:
  HeaderParser(std::string name, const std::vector<PcdFieldSpec>& required)
      : name_(std::move(name)), required_(required) {}

  [[noreturn]] void Fail(std::size_t line, const std::string& what) const {
    throw std::runtime_error(name_ + ":" + std::to_string(line) +
                             ": not a valid PCD file: " + what);
  }
  [[noreturn]] void Fail(const std::string& what) const {
    throw std::runtime_error(name_ + ": not a valid PCD file: " + what);
  }

  PcdHeader Parse(std::istream& in, std::uint64_t size) {
    PcdHeader h;
    std::string line;
    std::size_t number = 0;
    std::uint64_t offset = 0;
    std::vector<std::string> seen;
    bool has_data = false;
    std::vector<std::string> sizes, types, counts;
    bool has_width = false, has_points = false;
    while (!has_data) {
      if (!ReadLine(in, line, offset, size)) {
        Fail(number,
             "the header ends before its DATA line (FIELDS, WIDTH, POINTS and DATA "
             "are required)");
      }
      ++number;
      if (number > kMaxHeaderLines) Fail(number, "no DATA line in the first 256 lines");
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.empty() || line[0] == '#') continue;
      const std::vector<std::string> t = Tokens(line);
      if (t.empty()) continue;
      const std::string& key = t[0];
      static const char* const kKeys[] = {"VERSION", "FIELDS", "SIZE",      "TYPE",   "COUNT",
                                          "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
      if (std::find(std::begin(kKeys), std::end(kKeys), key) == std::end(kKeys)) {
        Fail(number, "unexpected header line '" + Printable(line) +
                         "' (expected VERSION, FIELDS, SIZE, TYPE, COUNT, WIDTH, HEIGHT, "
                         "VIEWPOINT, POINTS or DATA)");
      }
      if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
        Fail(number, key + " given twice");
      }
      seen.push_back(key);
      const std::vector<std::string> args(t.begin() + 1, t.end());
      if (key == "FIELDS") {
        if (args.empty() || args.size() > kMaxFields) Fail(number, "FIELDS: 1 to 256 names");
        for (const std::string& a : args) h.fields.push_back({a, 'F', 4, 1});
      } else if (key == "SIZE") {
        sizes = args;
      } else if (key == "TYPE") {
        types = args;
      } else if (key == "COUNT") {
        counts = args;
      } else if (key == "WIDTH") {
        if (args.size() != 1 || !ParseCount(args[0], kMaxPcdPoints, h.width)) {
          Fail(number, "WIDTH: one integer in [0, " + std::to_string(kMaxPcdPoints) + "]");
        }
        has_width = true;
      } else if (key == "HEIGHT") {
        if (args.size() != 1 || !ParseCount(args[0], kMaxPcdPoints, h.height) || h.height == 0) {
          Fail(number, "HEIGHT: one integer in [1, " + std::to_string(kMaxPcdPoints) + "]");
        }
      } else if (key == "VIEWPOINT") {
        bool ok = args.size() == 7;
        for (const std::string& a : args) {
          ok = ok && IsNumber(a) && std::isfinite(std::strtod(a.c_str(), nullptr));
        }
        if (!ok) Fail(number, "VIEWPOINT: seven finite numbers (tx ty tz qw qx qy qz)");
      } else if (key == "POINTS") {
        if (args.size() != 1 || !ParseCount(args[0], kMaxPcdPoints, h.points)) {
          Fail(number, "POINTS: one integer in [0, " + std::to_string(kMaxPcdPoints) + "], got '" +
                           Printable(line.substr(6)) + "'");
        }
        has_points = true;
      } else if (key == "DATA") {
        if (args.size() != 1 ||
            (args[0] != "ascii" && args[0] != "binary" && args[0] != "binary_compressed")) {
          Fail(number, "DATA: ascii, binary or binary_compressed");
        }
        h.data = args[0];
        has_data = true;
      }
    }
    h.data_offset = offset;
    if (h.fields.empty()) Fail("no FIELDS line");
    if (!has_width) Fail("no WIDTH line");
    if (!has_points) Fail("no POINTS line");
    const std::size_t n = h.fields.size();
    const auto per_field = [&](const std::vector<std::string>& values, const char* key) {
      if (values.size() != n) {
        Fail(std::string(key) + ": " + std::to_string(values.size()) + " values for " +
             std::to_string(n) + " fields");
      }
    };
    if (sizes.empty()) Fail("no SIZE line");
    if (types.empty()) Fail("no TYPE line");
    per_field(sizes, "SIZE");
    per_field(types, "TYPE");
    if (!counts.empty()) per_field(counts, "COUNT");
    std::uint64_t point_bytes = 0;
    for (std::size_t i = 0; i < n; ++i) {
      PcdHeader::Field& f = h.fields[i];
      std::uint64_t value = 0;
      if (!ParseCount(sizes[i], 8, value) ||
          (value != 1 && value != 2 && value != 4 && value != 8)) {
        Fail("SIZE of field '" + f.name + "': 1, 2, 4 or 8, got '" + Printable(sizes[i]) + "'");
      }
      f.size = static_cast<int>(value);
      if (types[i].size() != 1 || std::string("FIU").find(types[i][0]) == std::string::npos) {
        Fail("TYPE of field '" + f.name + "': F, I or U, got '" + Printable(types[i]) + "'");
      }
      f.type = types[i][0];
      if (f.type == 'F' && f.size != 4 && f.size != 8) {
        Fail("field '" + f.name + "': type F needs SIZE 4 or 8");
      }
      if (!counts.empty()) {
        if (!ParseCount(counts[i], kMaxCount, value) || value == 0) {
          Fail("COUNT of field '" + f.name + "': an integer in [1, " + std::to_string(kMaxCount) +
               "], got '" + Printable(counts[i]) + "'");
        }
        f.count = static_cast<int>(value);
      }
      point_bytes += static_cast<std::uint64_t>(f.size) * static_cast<std::uint64_t>(f.count);
    }
    h.point_bytes = point_bytes;
    if (h.width * h.height != h.points) {
      Fail("POINTS " + std::to_string(h.points) + " is not WIDTH x HEIGHT (" +
           std::to_string(h.width) + " x " + std::to_string(h.height) + ")");
    }
    for (const PcdFieldSpec& spec : required_) {
      const auto it = std::find_if(h.fields.begin(), h.fields.end(),
                                   [&](const PcdHeader::Field& f) { return f.name == spec.name; });
      if (it == h.fields.end()) Fail("field '" + spec.name + "' missing");
      const bool integer = spec.type == 'I' || spec.type == 'U';
      const bool type_ok = integer ? (it->type == 'I' || it->type == 'U') : it->type == spec.type;
      if (!type_ok || it->size != spec.size || it->count != 1) {
        Fail("field '" + spec.name + "' must be TYPE " + (integer ? "I or U" : "F") + ", SIZE " +
             std::to_string(spec.size) + ", COUNT 1");
      }
    }
    CheckData(in, h, size);
    return h;
  }

 private:
  // One line (without its '\n'), at most kMaxLineBytes, never past `size`.
  bool ReadLine(std::istream& in, std::string& line, std::uint64_t& offset, std::uint64_t size) {
    line.clear();
    while (offset < size) {
      const int c = in.get();
      if (c == std::char_traits<char>::eof()) return !line.empty();
      ++offset;
      if (c == '\n') return true;
      if (line.size() >= kMaxLineBytes) Fail("a line longer than 4096 bytes");
      line.push_back(static_cast<char>(c));
    }
    return !line.empty();
  }

  static std::string Printable(const std::string& text) {
    std::string out;
    for (const char c : text.substr(0, 40)) out.push_back(c >= 32 && c < 127 ? c : '?');
    return text.size() > 40 ? out + "..." : out;
  }

  void CheckData(std::istream& in, const PcdHeader& h, std::uint64_t size) {
    const std::uint64_t available = size - h.data_offset;
    if (h.data == "binary") {
      const std::uint64_t needed = h.points * h.point_bytes;
      if (available < needed) {
        Fail("binary data of " + std::to_string(h.points) + " points x " +
             std::to_string(h.point_bytes) + " bytes needs " + std::to_string(needed) +
             " bytes, the file holds " + std::to_string(available) + " after the header");
      }
      return;
    }
    if (h.data == "binary_compressed") {
      if (h.points == 0) return;
      unsigned char block[8] = {};
      if (available < 8 || !in.read(reinterpret_cast<char*>(block), 8)) {
        Fail("binary_compressed data: the 8-byte size block is missing");
      }
      const auto u32 = [&](int at) {
        return static_cast<std::uint64_t>(block[at]) |
               (static_cast<std::uint64_t>(block[at + 1]) << 8) |
               (static_cast<std::uint64_t>(block[at + 2]) << 16) |
               (static_cast<std::uint64_t>(block[at + 3]) << 24);
      };
      const std::uint64_t compressed = u32(0), uncompressed = u32(4);
      if (uncompressed != h.points * h.point_bytes) {
        Fail("binary_compressed data: " + std::to_string(uncompressed) +
             " uncompressed bytes, the header's points need " +
             std::to_string(h.points * h.point_bytes));
      }
      if (compressed == 0 || compressed > available - 8) {
        Fail("binary_compressed data: " + std::to_string(compressed) +
             " compressed bytes, the file holds " + std::to_string(available - 8));
      }
      return;
    }
    // ascii: one line of numbers per point, as many numbers as the fields' counts add up to.
    std::uint64_t values = 0;
    for (const PcdHeader::Field& f : h.fields) values += static_cast<std::uint64_t>(f.count);
    std::uint64_t offset = h.data_offset;
    std::string line;
    for (std::uint64_t i = 0; i < h.points;) {
      if (!ReadLine(in, line, offset, size)) {
        Fail("ascii data: " + std::to_string(i) + " point lines, the header says " +
             std::to_string(h.points));
      }
      if (!line.empty() && line.back() == '\r') line.pop_back();
      const std::vector<std::string> t = Tokens(line);
      if (t.empty()) continue;
      if (t.size() != values || !std::all_of(t.begin(), t.end(), IsNumber)) {
        Fail("ascii data: point " + std::to_string(i) + " is not " + std::to_string(values) +
             " numbers: '" + Printable(line) + "'");
      }
      ++i;
    }
  }

  std::string name_;
  const std::vector<PcdFieldSpec>& required_;
};

}  // namespace

PcdHeader CheckPcdStream(std::istream& in, std::uint64_t size, const std::string& name,
                         const std::vector<PcdFieldSpec>& required) {
  return HeaderParser(name, required).Parse(in, size);
}

PcdHeader CheckPcdFile(const std::filesystem::path& path,
                       const std::vector<PcdFieldSpec>& required) {
  const std::uintmax_t size = CheckInputFile(path, kMaxPcdBytes, "PCD file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": PCD file: cannot open for reading");
  return CheckPcdStream(in, size, path.string(), required);
}

}  // namespace vantage
