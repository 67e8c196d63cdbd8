// ZlibDeflater: one zlib stream (RFC 1950: header, deflate, Adler-32) compressed by ISA-L's igzip
// at level 1, stateful, handed out in pieces as the output buffer fills. The compressed bytes are
// a function of the input bytes alone (for one build of ISA-L on one kind of CPU): not of where
// the compressor's state lives in memory, nor of how the input is split between feed() calls
// beyond the split the caller makes (docs/reliability.md#determinism).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <vector>

struct isal_zstream;

namespace lambert {

class ZlibDeflateError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class ZlibDeflater {
public:
    // Receives each piece of the stream, in order, `n` > 0 bytes at most `out_bytes` long.
    using Sink = std::function<void(const uint8_t* data, std::size_t n)>;

    // `state`: where igzip's stream state (state_bytes() bytes, aligned to state_align()) lives;
    // nullptr puts it on the heap. Tests place it at chosen addresses to check that the bytes do
    // not depend on it; the caller keeps the memory alive for the deflater's life.
    explicit ZlibDeflater(Sink sink, std::size_t out_bytes, void* state = nullptr);
    ~ZlibDeflater();
    ZlibDeflater(const ZlibDeflater&) = delete;
    ZlibDeflater& operator=(const ZlibDeflater&) = delete;

    // The stream's first bytes, compressed on their own with a sync flush (zlib_deflate.cpp says why).
    static constexpr std::size_t kHeadBytes = 8;

    static std::size_t state_bytes();
    static std::size_t state_align();

    // Compresses `n` bytes (any size; 0 is allowed); `last` ends the stream and hands out
    // everything still buffered, trailer included. Nothing may be fed after `last`. Throws
    // ZlibDeflateError with igzip's code if it fails; the sink's exceptions pass through.
    void feed(const uint8_t* data, std::size_t n, bool last);

private:
    void feed_piece(const uint8_t* data, std::size_t n, bool last, bool sync_flush);
    void reset_output();
    void emit();

    Sink sink_;
    std::vector<uint8_t> level_buf_;
    std::vector<uint8_t> out_;
    std::unique_ptr<isal_zstream> owned_;  // when no `state` was given
    isal_zstream* stream_;
    std::array<uint8_t, kHeadBytes> head_{};
    std::size_t head_n_ = 0;
    bool started_ = false;
};

}  // namespace lambert
