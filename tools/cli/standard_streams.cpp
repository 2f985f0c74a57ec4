// Standard output that reports its write errors, standard error with cut lines (see
// standard_streams.hpp).
#include "cli/standard_streams.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <iostream>
#include <vector>

namespace dqanim::cli {
namespace {

/// Writes all of `data` to `fd`; the errno of the failure, or 0.
int writeAll(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return 0;
}

/// The bytes of the UTF-8 sequence that `lead` starts (1 for ASCII and for stray bytes).
std::size_t sequenceLength(unsigned char lead) {
  if (lead >= 0xF0 && lead <= 0xF7) return 4;
  if (lead >= 0xE0) return lead <= 0xEF ? 3 : 1;
  if (lead >= 0xC0) return 2;
  return 1;
}

std::string cutMarker(std::size_t dropped) {
  return "… (" + std::to_string(dropped) + " more bytes)";
}

}  // namespace

/// Standard output: a 64 KiB buffer written to descriptor 1, keeping the first failure's errno.
class StandardStreams::OutputBuffer : public std::streambuf {
 public:
  OutputBuffer() : buffer_(std::size_t{64} << 10) {
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (flush() != 0) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return flush() == 0 ? 0 : -1; }

 private:
  int flush() {
    const std::size_t size = static_cast<std::size_t>(pptr() - pbase());
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    if (error_ == 0 && size > 0) error_ = writeAll(STDOUT_FILENO, buffer_.data(), size);
    return error_;
  }

  std::vector<char> buffer_;
  int error_ = 0;
};

/// Standard error: written through at once (as std::cerr always is), each line cut at
/// kMaxMessageLineBytes; what a line loses is counted and said at its end.
class StandardStreams::MessageBuffer : public std::streambuf {
 public:
  ~MessageBuffer() override {
    if (dropped_ == 0) return;
    const std::string marker = cutMarker(dropped_);
    (void)writeAll(STDERR_FILENO, marker.data(), marker.size());
  }

 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    const char ch = traits_type::to_char_type(c);
    xsputn(&ch, 1);
    return c;
  }

  std::streamsize xsputn(const char* data, std::streamsize size) override {
    std::string out;
    out.reserve(static_cast<std::size_t>(std::min<std::streamsize>(size, 4096)));
    for (std::streamsize i = 0; i < size; ++i) {
      const char ch = data[i];
      if (ch == '\n') {
        if (dropped_ > 0) out += cutMarker(dropped_);
        out += '\n';
        column_ = 0;
        dropped_ = 0;
        continue;
      }
      const auto byte = static_cast<unsigned char>(ch);
      const bool continuation = (byte & 0xC0) == 0x80;
      // A character that does not fit whole is dropped with the rest of the line.
      if (dropped_ == 0 &&
          (continuation || column_ + sequenceLength(byte) <= kMaxMessageLineBytes)) {
        out += ch;
        ++column_;
      } else {
        ++dropped_;
      }
    }
    (void)writeAll(STDERR_FILENO, out.data(), out.size());
    return size;
  }

 private:
  std::size_t column_ = 0;
  std::size_t dropped_ = 0;
};

std::string cutMessageLine(std::string_view line, std::size_t max_bytes) {
  std::size_t kept = 0;
  while (kept < line.size()) {
    const std::size_t length = sequenceLength(static_cast<unsigned char>(line[kept]));
    if (kept + length > max_bytes) break;
    kept += length;
  }
  kept = std::min(kept, line.size());
  if (kept == line.size()) return std::string(line);
  return std::string(line.substr(0, kept)) + cutMarker(line.size() - kept);
}

StandardStreams::StandardStreams()
    : out_(std::make_unique<OutputBuffer>()), err_(std::make_unique<MessageBuffer>()) {
  previous_out_ = std::cout.rdbuf(out_.get());
  previous_err_ = std::cerr.rdbuf(err_.get());
}

StandardStreams::~StandardStreams() {
  std::cout.flush();
  std::cout.rdbuf(previous_out_);
  std::cerr.rdbuf(previous_err_);
}

int StandardStreams::finishStandardOutput() {
  std::cout.flush();
  return out_->error();
}

}  // namespace dqanim::cli
