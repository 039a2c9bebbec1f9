#pragma once
/// @file
/// The checks a PCD file passes before PCL reads it. PCL's reader trusts its header: a text file
/// or garbage header crashed it, `POINTS -5` or a claim of 4e9 points threw allocator messages
/// that name no file. CheckPcdFile parses the header (PCD v0.7: VERSION, FIELDS, SIZE, TYPE,
/// COUNT, WIDTH, HEIGHT, VIEWPOINT, POINTS, DATA) and checks the sizes it states against the
/// file's length, so that what reaches PCL is well formed and bounded.

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace vantage {

/// Bounds of a PCD input: 20 million points (a laser sweep has ~250 thousand, a camera frame
/// 300 thousand) and 2 GiB, so a cloud costs at most a few GB of memory once converted.
inline constexpr std::uint64_t kMaxPcdPoints = 20'000'000;
inline constexpr std::uintmax_t kMaxPcdBytes = std::uintmax_t{2} << 30;

/// One field a reader needs: its name, PCD type letter (F, I or U; I and U both accepted when
/// `type` is 'I' or 'U') and byte size, with COUNT 1.
struct PcdFieldSpec {
  std::string name;
  char type = 'F';
  int size = 4;
};

/// What the header says, once checked.
struct PcdHeader {
  struct Field {
    std::string name;
    char type = 'F';
    int size = 4;
    int count = 1;
  };
  std::vector<Field> fields;
  std::uint64_t width = 0;
  std::uint64_t height = 1;
  std::uint64_t points = 0;
  std::string data;  ///< ascii, binary or binary_compressed
  std::uint64_t point_bytes = 0;
  std::uint64_t data_offset = 0;  ///< byte offset of the data section
};

/// Parses and checks the header of `path`, and the data section's size against it (binary: the
/// bytes; compressed: the block sizes; ascii: one line of numbers per point). Every field in
/// `required` must be present with its type, size and COUNT 1.
/// @throws std::runtime_error "PATH: ..." naming the header line or field that is wrong and
/// the allowed values (also for a FIFO, a directory or a file over kMaxPcdBytes).
PcdHeader CheckPcdFile(const std::filesystem::path& path,
                       const std::vector<PcdFieldSpec>& required);

/// CheckPcdFile's work on a stream of `size` bytes positioned at its start (`name` only names it
/// in messages). Reads the header and, for ascii data, every line; never more than `size` bytes.
PcdHeader CheckPcdStream(std::istream& in, std::uint64_t size, const std::string& name,
                         const std::vector<PcdFieldSpec>& required);

}  // namespace vantage
