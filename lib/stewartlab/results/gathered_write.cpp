#include "stewartlab/results/gathered_write.hpp"

#include <limits.h>
#include <sys/uio.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace stewartlab {
namespace {

// Writes below this size are copied: a piece of its own costs more than their copy.
constexpr std::size_t kInPlaceBytes = 4096;

}  // namespace

GatheredWrite::GatheredWrite(std::size_t head) : copied_(head, 0), size_(head) {
  pieces_.push_back({nullptr, 0, head});
}

void GatheredWrite::keep_in_place(const void* data, std::size_t size) {
  if (size >= kInPlaceBytes) in_place_[static_cast<const unsigned char*>(data)] = size;
}

void GatheredWrite::copy(const unsigned char* s, std::size_t n) {
  Piece& last = pieces_.back();
  if (last.in_place) {
    pieces_.push_back({nullptr, copied_.size(), n});
  } else {
    last.size += n;  // copied_ ends with the last piece's bytes
  }
  copied_.insert(copied_.end(), s, s + n);
  size_ += n;
}

GatheredWrite::int_type GatheredWrite::overflow(int_type c) {
  if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
  const auto byte = static_cast<unsigned char>(c);
  copy(&byte, 1);
  return c;
}

std::streamsize GatheredWrite::xsputn(const char* s, std::streamsize n) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(s);
  const auto size = static_cast<std::size_t>(n);
  const auto kept = in_place_.find(bytes);
  if (kept != in_place_.end() && size <= kept->second) {
    pieces_.push_back({bytes, 0, size});
    size_ += size;
  } else {
    copy(bytes, size);
  }
  return n;
}

template <class Visit>
void GatheredWrite::each_piece(Visit visit) const {
  for (const Piece& p : pieces_) visit(p.in_place ? p.in_place : copied_.data() + p.at, p.size);
}

std::uint32_t GatheredWrite::crc32_after(std::size_t skip) const {
  uLong crc = crc32(0L, Z_NULL, 0);
  each_piece([&](const unsigned char* data, std::size_t size) {
    const std::size_t drop = std::min(skip, size);
    skip -= drop;
    if (size > drop) crc = crc32_z(crc, data + drop, size - drop);
  });
  return static_cast<std::uint32_t>(crc);
}

void GatheredWrite::write_to(int fd, const std::string& what) const {
  std::vector<iovec> iov;
  each_piece([&](const unsigned char* data, std::size_t size) {
    if (size > 0) iov.push_back({const_cast<unsigned char*>(data), size});
  });
  for (std::size_t first = 0; first < iov.size();) {
    const int count = static_cast<int>(std::min<std::size_t>(iov.size() - first, IOV_MAX));
    ssize_t n = ::writev(fd, iov.data() + first, count);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      throw std::runtime_error(what + ": " + std::strerror(n < 0 ? errno : EIO));
    }
    // Past the pieces written whole, then into a piece written in part.
    for (auto left = static_cast<std::size_t>(n); left > 0;) {
      iovec& v = iov[first];
      const std::size_t step = std::min(left, v.iov_len);
      v.iov_base = static_cast<unsigned char*>(v.iov_base) + step;
      v.iov_len -= step;
      left -= step;
      if (v.iov_len == 0) ++first;
    }
  }
}

}  // namespace stewartlab
