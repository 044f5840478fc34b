// Splits a byte stream into lines at CR, LF or CRLF with a bounded buffer: a line longer than the
// limit is discarded and counted, and framing resumes at the next line end.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>

namespace lodestone {

class LineFramer {
 public:
  explicit LineFramer(std::size_t max_line_bytes) : max_(max_line_bytes) { buf_.reserve(max_); }

  // Calls on_line(std::string_view) for every complete non-empty line, without its terminator.
  // Empty lines (the LF of a CRLF, blank lines) are skipped. Returns how many overlong lines were
  // discarded in this call. The count is the same however the stream is split into calls.
  template <class OnLine>
  std::size_t feed(std::span<const std::uint8_t> bytes, OnLine&& on_line) {
    std::size_t overlong = 0;
    const char* p = reinterpret_cast<const char*>(bytes.data());
    const char* const end = p + bytes.size();
    while (p < end) {
      const char* eol = find_line_end(p, end);
      if (eol == end) {
        keep_partial(p, end, overlong);
        break;
      }
      const auto n = static_cast<std::size_t>(eol - p);
      if (discarding_) {
        discarding_ = false;  // counted when the line first outgrew the buffer
      } else if (buf_.empty()) {
        // Fast path: the whole line is inside this chunk, so no copy is made.
        if (n > max_) ++overlong;
        else if (n > 0) on_line(std::string_view(p, n));
      } else {
        if (buf_.size() + n > max_) {
          ++overlong;
        } else {
          buf_.append(p, n);
          on_line(std::string_view(buf_));
        }
        buf_.clear();
      }
      p = eol + 1;
    }
    return overlong;
  }

  void reset() {
    buf_.clear();
    discarding_ = false;
  }

  // The first CR or LF in [p, end), or end. memchr rather than a byte loop: every text parser
  // and the detector scan each byte for these two, and memchr does it a word at a time.
  static const char* find_line_end(const char* p, const char* end) {
    const auto n = static_cast<std::size_t>(end - p);
    const void* lf = n ? std::memchr(p, '\n', n) : nullptr;
    const char* stop = lf ? static_cast<const char*>(lf) : end;
    const void* cr = stop > p ? std::memchr(p, '\r', static_cast<std::size_t>(stop - p)) : nullptr;
    return cr ? static_cast<const char*>(cr) : stop;
  }
  std::size_t pending_bytes() const { return buf_.size(); }
  std::size_t max_line_bytes() const { return max_; }

 private:
  void keep_partial(const char* p, const char* end, std::size_t& overlong) {
    if (discarding_) return;
    const auto n = static_cast<std::size_t>(end - p);
    if (buf_.size() + n > max_) {
      ++overlong;
      buf_.clear();
      discarding_ = true;
      return;
    }
    buf_.append(p, n);
  }

  std::size_t max_;
  std::string buf_;
  bool discarding_ = false;
};

}  // namespace lodestone
