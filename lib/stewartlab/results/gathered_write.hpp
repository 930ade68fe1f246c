#pragma once
// Bytes to write as one writev(2), gathered from an encoder's output: its small writes copied
// into one buffer, and each large write of a known buffer (a journal record's signals, megabytes)
// referred to where it lies instead of copied. The journal (trial_journal.cpp) encodes a record's
// CBOR with nlohmann::json into one: the library writes a binary value's bytes straight from the
// value's storage, which the caller keeps alive until the write.
#include <cstddef>
#include <cstdint>
#include <map>
#include <streambuf>
#include <string>
#include <vector>

namespace stewartlab {

class GatheredWrite : public std::streambuf {
 public:
  // `head`: bytes left zero at the start (a frame to fill in before writing).
  explicit GatheredWrite(std::size_t head);

  // A buffer that stays alive and unchanged until write_to: a write of all or the start of it
  // is referred to, not copied.
  void keep_in_place(const void* data, std::size_t size);

  std::size_t size() const { return size_; }
  // The `head` bytes, to fill in.
  unsigned char* head() { return copied_.data(); }
  // The CRC-32 (zlib's) of the bytes after the first `skip` (within `head`).
  std::uint32_t crc32_after(std::size_t skip) const;
  // Writes everything to `fd` (writev, as many calls as IOV_MAX and short writes need); a
  // failure throws std::runtime_error with `what` and the system's reason.
  void write_to(int fd, const std::string& what) const;

 protected:
  int_type overflow(int_type c) override;
  std::streamsize xsputn(const char* s, std::streamsize n) override;

 private:
  // A piece: `size` bytes at `in_place` or (null) at offset `at` of copied_.
  struct Piece {
    const unsigned char* in_place;
    std::size_t at, size;
  };
  void copy(const unsigned char* s, std::size_t n);
  template <class Visit>
  void each_piece(Visit visit) const;

  std::vector<unsigned char> copied_;
  std::vector<Piece> pieces_;
  std::map<const unsigned char*, std::size_t> in_place_;  // start -> size
  std::size_t size_ = 0;
};

}  // namespace stewartlab
