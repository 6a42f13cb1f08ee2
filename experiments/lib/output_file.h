#pragma once
// A result file written under a temporary name and renamed into place by
// commit(), so no partial file ever looks complete. Without commit() (an
// error, an interruption) the temporary file is removed.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace rli {

class OutputFile {
 public:
  explicit OutputFile(std::filesystem::path path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::ostream& stream() { return out_; }
  void commit();  // flush, check, rename into place; throws on failure

 private:
  std::filesystem::path path_, temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

// CRC-32 (the zlib polynomial) of data, continuing from crc; the checksum
// line of checkpoints and agent files.
std::uint32_t crc32(std::string_view data, std::uint32_t crc = 0);
std::string crc32_hex(std::uint32_t crc);  // 8 lower-case hexadecimal digits

// "crc32:XXXXXXXX, N bytes" of a file's whole content; throws std::runtime_error.
std::string file_digest(const std::filesystem::path& path);

// Removes NAME.tmp.PID files in folder left by a process that no longer
// runs (a killed run); a live process's temporaries are kept. With names
// empty, every NAME qualifies.
void remove_stale_temporaries(const std::filesystem::path& folder, const std::vector<std::string>& names);

}  // namespace rli
