#include "image/zlib_deflate.hpp"

#include <algorithm>
#include <cstring>
#include <new>
#include <string>
#include <utility>

#include <isa-l/igzip_lib.h>

namespace lambert {

// kHeadBytes: the bytes of a new stream that go through igzip's finish code, not its level-1 body.
//
// Why: on the first call of a stream (no history yet), the body of ISA-L 2.30
// (igzip_icf_body_h1_gr_bt.asm, label .write_first_byte; still so upstream) hashes the stream's
// third byte from the register that holds the address of the isal_zstream, not from the input.
// That byte's position lands in a hash bucket chosen by the state's address, where a later
// lookup can find it instead of the bucket's reset value; the match it then picks is a valid one
// (igzip compares the bytes) but may lie at another distance, e.g. a run of zeros 2 bytes
// closer. So the same pixels gave other bytes in another process or heap layout
// (docs/reliability.md#determinism).
//
// How it is avoided: the first kHeadBytes go in a call of their own with SYNC_FLUSH. The body
// leaves an input shorter than its 16-byte margin to the finish code (isal_deflate_icf_finish),
// which hashes the first byte from the input and marks the stream as having history, so the
// body never takes that path. The flush costs one short deflate block and an empty stored
// block (a few dozen bytes a stream); the result is a valid stream whatever igzip's internals.
// More than LAST_BYTES_COUNT (3) so that the finish code hashes, at most 16 (the margin).
static_assert(ZlibDeflater::kHeadBytes > 3 && ZlibDeflater::kHeadBytes <= 16);

std::size_t ZlibDeflater::state_bytes() { return sizeof(isal_zstream); }
std::size_t ZlibDeflater::state_align() { return alignof(isal_zstream); }

ZlibDeflater::ZlibDeflater(Sink sink, std::size_t out_bytes, void* state)
    : sink_(std::move(sink)), level_buf_(ISAL_DEF_LVL1_DEFAULT), out_(std::max<std::size_t>(out_bytes, 64)) {
    if (state) {
        stream_ = new (state) isal_zstream();  // value-initialised: all zero, as from the heap
    } else {
        owned_ = std::make_unique<isal_zstream>();
        stream_ = owned_.get();
    }
    isal_deflate_init(stream_);
    stream_->level = 1;
    stream_->level_buf = level_buf_.data();
    stream_->level_buf_size = static_cast<uint32_t>(level_buf_.size());
    stream_->gzip_flag = IGZIP_ZLIB;  // zlib header and Adler-32 trailer
    stream_->flush = NO_FLUSH;
    reset_output();
}

ZlibDeflater::~ZlibDeflater() = default;  // isal_zstream is trivially destructible

void ZlibDeflater::feed(const uint8_t* data, std::size_t n, bool last) {
    if (!started_) {
        // The head is collected first (a caller may feed fewer bytes at a time).
        const std::size_t take = std::min(n, head_.size() - head_n_);
        if (take != 0) std::memcpy(head_.data() + head_n_, data, take);
        head_n_ += take;
        data += take;
        n -= take;
        if (head_n_ < head_.size() && !last) return;
        started_ = true;
        const bool only = last && n == 0;  // the whole stream fits in the head: all finish code anyway
        feed_piece(head_.data(), head_n_, only, !only);
        if (only) return;
    }
    constexpr std::size_t kPiece = std::size_t(1) << 30;  // igzip counts input in 32 bits
    while (n > kPiece) {
        feed_piece(data, kPiece, false, false);
        data += kPiece;
        n -= kPiece;
    }
    if (n != 0 || last) feed_piece(data, n, last, false);
}

void ZlibDeflater::feed_piece(const uint8_t* data, std::size_t n, bool last, bool sync_flush) {
    stream_->next_in = const_cast<uint8_t*>(data);  // igzip's API is not const-correct; it only reads
    stream_->avail_in = static_cast<uint32_t>(n);
    stream_->end_of_stream = last ? 1 : 0;
    stream_->flush = sync_flush ? SYNC_FLUSH : NO_FLUSH;
    // Done when the input is consumed and, for the end or a flush, igzip is back at a block
    // boundary (ZSTATE_NEW_HDR after SYNC_FLUSH) or at the end of the stream.
    const auto done = [&] {
        if (stream_->avail_in != 0) return false;
        if (last) return stream_->internal_state.state == ZSTATE_END;
        return !sync_flush || stream_->internal_state.state == ZSTATE_NEW_HDR;
    };
    do {
        const int rc = isal_deflate(stream_);
        if (rc != COMP_OK)
            throw ZlibDeflateError("igzip compression failed (isal_deflate returned " + std::to_string(rc) + ")");
        if (stream_->avail_out == 0) emit();
    } while (!done());
    stream_->flush = NO_FLUSH;
    if (last) emit();
}

void ZlibDeflater::reset_output() {
    stream_->next_out = out_.data();
    stream_->avail_out = static_cast<uint32_t>(out_.size());
}

void ZlibDeflater::emit() {
    const std::size_t n = out_.size() - stream_->avail_out;
    if (n != 0) sink_(out_.data(), n);
    reset_output();
}

}  // namespace lambert
