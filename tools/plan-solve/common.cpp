#include "common.hpp"

#include <sys/resource.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace artiplan::cli {

void keep_freed_memory_for_reuse() {
#if defined(__GLIBC__)
  // Blocks up to 1 GiB come from the heap, not from one mmap each (which munmap returns on free), and the
  // heap's top is neither trimmed nor grown by less than 64 MiB at a time. Peak RSS grows by about 5 %.
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 64 << 20);
#endif
}

std::size_t process_peak_resident_bytes() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return 0;
  return static_cast<std::size_t>(usage.ru_maxrss) * 1024;  // Linux reports KiB
}

std::string domains_directory() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("ARTIPLAN_DOMAINS"); env != nullptr && fs::is_directory(env)) return env;
  if (fs::is_directory(ARTIPLAN_SOURCE_DOMAINS)) return ARTIPLAN_SOURCE_DOMAINS;
  return ARTIPLAN_INSTALLED_DOMAINS;
}

std::string bundled_directory(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path source = fs::path(ARTIPLAN_SOURCE_DOMAINS).parent_path() / name;
  if (fs::is_directory(source)) return source.string();
  return (fs::path(ARTIPLAN_INSTALLED_DOMAINS).parent_path() / name).string();
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path + ": " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_file(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
    out << text;
    if (!out.flush()) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) throw std::runtime_error("cannot write " + path + ": " + error.message());
}

}  // namespace artiplan::cli
