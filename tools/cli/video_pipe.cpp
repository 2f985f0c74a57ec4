// ffmpeg through a pipe (see video_pipe.hpp).
#include "cli/video_pipe.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <vector>

#include "dqanim/common/number_format.hpp"

namespace dqanim::cli {

namespace fs = std::filesystem;

std::optional<fs::path> findOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::string_view rest(path);
  while (true) {
    const std::size_t colon = rest.find(':');
    const std::string_view dir = rest.substr(0, colon);
    const fs::path candidate = fs::path(dir.empty() ? "." : std::string(dir)) / program;
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) && access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
    if (colon == std::string_view::npos) return std::nullopt;
    rest.remove_prefix(colon + 1);
  }
}

Result<VideoPipe> VideoPipe::start(const fs::path& output, int width, int height, double fps) {
  const std::string ext = output.extension().string();
  if (ext != ".mp4" && ext != ".gif") {
    return Error{"--video " + output.string() + ": expected a file name ending in .mp4 or .gif"};
  }
  const auto ffmpeg = findOnPath("ffmpeg");
  if (!ffmpeg) {
    return Error{
        "--video needs ffmpeg, which is not on PATH; install it (Debian: apt-get install "
        "ffmpeg) or leave out --video"};
  }
  VideoPipe v;
  v.output_ = output;
  v.width_ = width;
  v.height_ = height;
  const fs::path dir = output.has_parent_path() ? output.parent_path() : fs::path(".");
  std::string temporary_name = ".";
  temporary_name.append(output.stem().string());
  temporary_name.append(".");
  temporary_name.append(std::to_string(getpid()));
  temporary_name.append(".tmp");
  temporary_name.append(ext);
  v.temporary_ = dir / temporary_name;
  std::error_code ec;
  if (output.has_parent_path()) fs::create_directories(output.parent_path(), ec);

  char size[64];
  std::snprintf(size, sizeof size, "%dx%d", width, height);
  const std::string rate = formatShortest(fps);
  std::vector<std::string> args = {
      ffmpeg->string(), "-nostdin", "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt",
      "rgb24",          "-s",       size, "-r",        rate,    "-i", "pipe:0"};
  if (ext == ".gif") {
    args.insert(args.end(), {"-vf", "split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse",
                             "-loop", "0"});
  } else {
    args.insert(args.end(), {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-pix_fmt",
                             "yuv420p", "-movflags", "+faststart"});
  }
  args.push_back(v.temporary_.string());

  int fds[2];
  if (pipe(fds) != 0)
    return Error{std::string("--video: cannot create a pipe: ") + std::strerror(errno)};
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    return Error{std::string("--video: cannot start ffmpeg: ") + std::strerror(errno)};
  }
  if (pid == 0) {
    // Own process group: a Ctrl-C at the terminal reaches dqanim, which decides what to do.
    setpgid(0, 0);
    dup2(fds[0], STDIN_FILENO);
    close(fds[0]);
    close(fds[1]);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(fds[0]);
  fcntl(fds[1], F_SETFD, FD_CLOEXEC);
  v.fd_ = fds[1];
  v.pid_ = pid;
  return v;
}

VideoPipe::VideoPipe(VideoPipe&& o) noexcept
    : output_(std::move(o.output_)),
      temporary_(std::move(o.temporary_)),
      fd_(o.fd_),
      pid_(o.pid_),
      width_(o.width_),
      height_(o.height_) {
  o.fd_ = -1;
  o.pid_ = -1;
}

VideoPipe::~VideoPipe() { abandon(); }

Result<void> VideoPipe::write(const image::Image& image) {
  if (fd_ < 0) return Error{"--video: the video is already closed"};
  if (image.width != width_ || image.height != height_ || image.channels != 3) {
    return Error{"--video: a frame has the wrong size or channel count"};
  }
  const std::uint8_t* p = image.pixels.data();
  std::size_t left = image.pixels.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return Error{std::string("--video: ffmpeg stopped reading frames: ") + std::strerror(errno)};
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return {};
}

Result<void> VideoPipe::commit() {
  if (fd_ >= 0) close(fd_);
  fd_ = -1;
  int status = 0;
  while (pid_ > 0 && waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::error_code ec;
    fs::remove(temporary_, ec);
    return Error{"--video " + output_.string() + ": ffmpeg failed (exit status " +
                 std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")"};
  }
  std::error_code ec;
  fs::rename(temporary_, output_, ec);
  if (ec) {
    fs::remove(temporary_, ec);
    return Error{"--video " + output_.string() +
                 ": cannot rename the video into place: " + ec.message()};
  }
  return {};
}

void VideoPipe::abandon() {
  if (fd_ >= 0) close(fd_);
  fd_ = -1;
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    std::error_code ec;
    fs::remove(temporary_, ec);
  }
}

}  // namespace dqanim::cli
