#include "stwo/io/files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "stwo/model/scenario.hpp"

namespace stwo {

namespace fs = std::filesystem;

std::string cannot_read(const std::string& path, int error) {
  const std::string why = error == ENOENT   ? std::string("no such file")
                          : error == EISDIR ? std::string("is a directory")
                          : error == EACCES ? std::string("permission denied")
                                            : std::string(std::strerror(error));
  return path + ": cannot read (" + why + ")";
}

std::string read_text_file(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(cannot_read(path, EISDIR));
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(cannot_read(path, errno != 0 ? errno : ENOENT));
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw InputError(path + ": read error");
  return s.str();
}

namespace {

// The process umask, read once (umask() can only be read by setting it).
mode_t process_umask() {
  static const mode_t mask = [] {
    const mode_t m = ::umask(077);
    ::umask(m);
    return m;
  }();
  return mask;
}

bool write_all(int fd, const std::string& content) {
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

// Makes the rename itself durable; best effort (some file systems refuse).
void sync_directory(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

}  // namespace

void write_file_atomic(const std::string& path, const std::string& content) {
  std::error_code dir_ec;
  if (!path.empty() && (path.back() == '/' || fs::is_directory(path, dir_ec)))
    throw InputError(path + ": is a directory; give the path of a file to write");
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string tmpl = (dir / (target.filename().string() + ".tmp-XXXXXX")).string();
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back('\0');
  const mode_t mask = process_umask();
  const int fd = ::mkostemp(name.data(), O_CLOEXEC);
  if (fd < 0) throw InputError(path + ": cannot write (" + std::strerror(errno) + ")");
  const std::string tmp(name.data());
  auto fail = [&](const std::string& what) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    ::unlink(tmp.c_str());
    throw InputError(path + ": " + what + " (" + why + ")");
  };
  if (::fchmod(fd, 0666 & ~mask) != 0) fail("cannot write");
  if (!write_all(fd, content)) fail("write failed");
  if (::fsync(fd) != 0) fail("write failed");
  if (::close(fd) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw InputError(path + ": write failed (" + why + ")");
  }
  // rename() replaces a symlink at PATH itself, never the file it points to.
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw InputError(path + ": cannot write (" + why + ")");
  }
  sync_directory(dir);
}

void refuse_same_file(const std::string& out, const std::string& input, const std::string& what,
                      const std::string& option) {
  if (out.empty() || input.empty()) return;
  std::error_code ec;
  bool same = fs::exists(out, ec) && fs::exists(input, ec) && fs::equivalent(out, input, ec);
  if (!same) {
    // Not both there yet: compare the paths they would resolve to.
    auto resolved = [&ec](const std::string& p) {
      fs::path r = fs::weakly_canonical(p, ec).lexically_normal();
      return r.has_filename() ? r : r.parent_path();  // "dir/" is "dir"
    };
    const fs::path a = resolved(out);
    const fs::path b = ec ? fs::path() : resolved(input);
    same = !ec && a == b;
  }
  if (same)
    throw InputError(option + " " + out + " is the " + what + "; refusing to overwrite an input (choose another " +
                     option + ")");
}

void refuse_directory_output(const std::string& out, const std::string& example, const std::string& option) {
  std::error_code ec;
  if (out.empty() || (out.back() != '/' && !fs::is_directory(out, ec))) return;
  const std::string dir = out.back() == '/' ? out : out + "/";
  throw InputError(option + " " + out + " names a directory; " + option + " is the file to write (e.g. " + option +
                   " " + dir + example + ")");
}

}  // namespace stwo
