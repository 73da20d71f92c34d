#include "toile/file_io.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>
#include <random>
#include <string>

#include "toile/error.hpp"

namespace fs = std::filesystem;

namespace toile {
namespace {

constexpr std::string_view kTempMarker = ".tmp-";

std::string errno_text(int err = errno) {
  return std::strerror(err);
}

[[noreturn]] void fail(const fs::path& shown, const std::string& what, int err = errno) {
  throw OutputError("cannot write " + shown.string() + ": " + what +
                    (err != 0 ? ": " + errno_text(err) : std::string()));
}

// A tag of this machine for temporary names (FNV-1a of the host name), so a
// save never takes a temporary file written from another machine into a
// shared folder for one of a dead process of its own.
std::string host_tag() {
  char name[256] = {};
  ::gethostname(name, sizeof name - 1);
  std::uint32_t h = 2166136261u;
  for (const char* c = name; *c != '\0'; ++c) {
    h = (h ^ static_cast<unsigned char>(*c)) * 16777619u;
  }
  char hex[9];
  std::snprintf(hex, sizeof hex, "%08x", h);
  return hex;
}

// ".<target>.tmp-<host>-<pid>-<random>".
fs::path temp_path_for(const fs::path& target) {
  std::random_device rd;
  return target.parent_path() /
         ("." + target.filename().string() + std::string(kTempMarker) + host_tag() + "-" +
          std::to_string(::getpid()) + "-" + std::to_string(rd()));
}

// The pid in a temporary name of this machine, or nothing.
std::optional<pid_t> pid_of_own_temp(std::string_view name) {
  const std::size_t at = name.rfind(kTempMarker);
  if (!name.starts_with('.') || at == std::string_view::npos) return std::nullopt;
  std::string_view rest = name.substr(at + kTempMarker.size());
  const std::string host = host_tag() + "-";
  if (!rest.starts_with(host)) return std::nullopt;
  rest.remove_prefix(host.size());
  pid_t pid = 0;
  const auto [end, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), pid);
  if (ec != std::errc() || pid <= 0 || end == rest.data() + rest.size() || *end != '-') {
    return std::nullopt;
  }
  return pid;
}

bool process_alive(pid_t pid) {
  return ::kill(pid, 0) == 0 || errno != ESRCH;
}

// Removes the temporary files in `dir` whose saving process is gone (killed
// mid-save, or the machine lost power). A process that is still alive may
// be saving into them, so they are left.
void remove_dead_saves_temps(const fs::path& dir) {
  DIR* d = ::opendir(dir.c_str());
  if (d == nullptr) return;
  while (const dirent* entry = ::readdir(d)) {
    const std::optional<pid_t> pid = pid_of_own_temp(entry->d_name);
    if (!pid || process_alive(*pid)) continue;
    struct stat st {};
    if (::fstatat(::dirfd(d), entry->d_name, &st, AT_SYMLINK_NOFOLLOW) == 0 &&
        S_ISREG(st.st_mode)) {
      ::unlinkat(::dirfd(d), entry->d_name, 0);
    }
  }
  ::closedir(d);
}

// SIGPIPE held back while writing to a pipe, so a reader that has gone gives
// EPIPE (an OutputError) instead of killing the process.
class SigpipeHeld {
 public:
  SigpipeHeld() {
    sigemptyset(&pipe_);
    sigaddset(&pipe_, SIGPIPE);
    sigset_t pending;
    sigpending(&pending);
    was_pending_ = sigismember(&pending, SIGPIPE) == 1;
    pthread_sigmask(SIG_BLOCK, &pipe_, &old_);
  }
  ~SigpipeHeld() {
    if (raised_ && !was_pending_) {
      const timespec now{};
      sigtimedwait(&pipe_, nullptr, &now);
    }
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  SigpipeHeld(const SigpipeHeld&) = delete;
  SigpipeHeld& operator=(const SigpipeHeld&) = delete;
  void note_epipe() { raised_ = true; }

 private:
  sigset_t pipe_{}, old_{};
  bool was_pending_ = false, raised_ = false;
};

// Writes all of `bytes` to `fd`; returns 0 or the errno of the failure.
int write_all(int fd, std::string_view bytes) {
  SigpipeHeld held;
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      if (err == EPIPE) held.note_epipe();
      return err;
    }
    written += static_cast<std::size_t>(n);
  }
  return 0;
}

// The descriptor a path of the standard streams names: /dev/stdout,
// /dev/stderr, /dev/fd/N, /proc/self/fd/N. Written through the descriptor
// itself, so a shell's redirection (`>`, `>>`, `|`) means what it says.
std::optional<int> standard_stream_fd(const fs::path& path) {
  const std::string s = path.string();
  if (s == "/dev/stdout") return STDOUT_FILENO;
  if (s == "/dev/stderr") return STDERR_FILENO;
  for (const std::string_view prefix : {"/dev/fd/", "/proc/self/fd/"}) {
    if (!s.starts_with(prefix)) continue;
    int fd = -1;
    const char* first = s.data() + prefix.size();
    const auto [end, ec] = std::from_chars(first, s.data() + s.size(), fd);
    if (ec == std::errc() && end == s.data() + s.size() && end != first && fd >= 0) return fd;
  }
  return std::nullopt;
}

void write_to_descriptor(int fd, std::string_view bytes, const fs::path& shown) {
  if (const int err = write_all(fd, bytes)) fail(shown, "write failed", err);
}

// A character device or FIFO: opened for writing (a FIFO waits for its
// reader, as any writer does) and written in order.
void write_directly(const fs::path& path, std::string_view bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) fail(path, "cannot open");
  const int err = write_all(fd, bytes);
  ::close(fd);
  if (err != 0) fail(path, "write failed", err);
}

// A Unix socket: connected to and written in order.
void write_to_socket(const fs::path& path, std::string_view bytes) {
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  if (path.native().size() >= sizeof address.sun_path) fail(path, "socket path too long", 0);
  std::memcpy(address.sun_path, path.c_str(), path.native().size());
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) fail(path, "cannot open a socket");
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    const int err = errno;
    ::close(fd);
    fail(path, "cannot connect to the socket", err);
  }
  const int err = write_all(fd, bytes);
  ::close(fd);
  if (err != 0) fail(path, "write failed", err);
}

// Write, flush, rename: `target` is the final regular file (links already
// followed) or a new name; `replaced` its status when it exists.
void replace_atomically(const fs::path& target, const struct stat* replaced, std::string_view bytes,
                        const fs::path& shown) {
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  remove_dead_saves_temps(dir);
  const fs::path tmp = temp_path_for(dir / target.filename());
  // A new file gets the usual 0666 less the umask; a replaced one its own bits.
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) fail(shown, "cannot create a temporary file in " + dir.string());
  const auto abandon = [&](const std::string& what) {
    const int err = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    fail(shown, what, err);
  };
  if (replaced != nullptr) {
    if (::fchmod(fd, replaced->st_mode & 07777) != 0) abandon("cannot keep the file's permissions");
    // Keeping the owner needs the right to give files away (root); without
    // it the new file is the writer's, as with any editor that saves this way.
    if (replaced->st_uid != ::geteuid() || replaced->st_gid != ::getegid()) {
      static_cast<void>(::fchown(fd, replaced->st_uid, replaced->st_gid));
    }
  }
  if (const int err = write_all(fd, bytes)) {
    errno = err;
    abandon("write failed");
  }
  if (::fsync(fd) != 0) abandon("fsync failed");
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    fail(shown, "close failed", err);
  }
  if (::rename(tmp.c_str(), target.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    fail(shown, "rename failed", err);
  }
  // The rename itself reaches the disk with its folder.
  const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd >= 0) {
    ::fsync(dir_fd);
    ::close(dir_fd);
  }
}

// A path that names nothing: a new file, unless it is a link to nothing.
void write_new_file(const fs::path& path, std::string_view bytes) {
  struct stat link {};
  if (::lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode)) {
    std::error_code ec;
    const fs::path to = fs::read_symlink(path, ec);
    fail(path,
         "it is a symbolic link to " + (ec ? std::string("a missing file") : to.string()) +
             ", which does not exist; not writing through a dangling link",
         0);
  }
  replace_atomically(path, nullptr, bytes, path);
}

}  // namespace

bool is_save_temp_name(std::string_view name) {
  return name.starts_with('.') && name.find(kTempMarker) != std::string_view::npos;
}

void write_file_atomically(const fs::path& path, std::string_view bytes) {
  if (const std::optional<int> fd = standard_stream_fd(path)) {
    write_to_descriptor(*fd, bytes, path);
    return;
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno != ENOENT) fail(path, "cannot look at the target");
    write_new_file(path, bytes);
    return;
  }
  if (S_ISREG(st.st_mode)) {
    std::error_code ec;
    const fs::path target = fs::canonical(path, ec);
    if (ec) fail(path, "cannot follow its links: " + ec.message(), 0);
    replace_atomically(target, &st, bytes, path);
  } else if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {
    write_directly(path, bytes);
  } else if (S_ISSOCK(st.st_mode)) {
    write_to_socket(path, bytes);
  } else if (S_ISDIR(st.st_mode)) {
    fail(path, "it is a directory", 0);
  } else if (S_ISBLK(st.st_mode)) {
    fail(path, "it is a block device (a disk); refusing to write over it", 0);
  } else {
    fail(path, "it is not a regular file, device, FIFO or socket", 0);
  }
}

std::string read_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path + ": no such file");
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path + ": not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path + ": read error");
  return bytes;
}

}  // namespace toile
