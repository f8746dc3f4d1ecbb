#include "coordinator/study/checkpoint_envelope.h"

#include <cstdint>
#include <cstring>

namespace sprung::coordinator {
namespace {

constexpr char kMagic[] = "SPRUNGCK1";
constexpr size_t kMagicSize = sizeof(kMagic) - 1;

void PutU64(std::string& out, uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

void PutDoubles(std::string& out, const std::vector<double>& values) {
  PutU64(out, values.size());
  for (double d : values) {
    uint64_t bits;
    std::memcpy(&bits, &d, sizeof bits);
    PutU64(out, bits);
  }
}

class Reader {
 public:
  explicit Reader(const std::string& s) : s_(s) {}
  bool U64(uint64_t& v) {
    if (s_.size() - pos_ < 8) return false;
    v = 0;
    for (int i = 0; i < 8; ++i) v |= uint64_t{static_cast<unsigned char>(s_[pos_ + i])} << (8 * i);
    pos_ += 8;
    return true;
  }
  bool Doubles(std::vector<double>& out) {
    uint64_t n;
    if (!U64(n) || n > (s_.size() - pos_) / 8) return false;
    out.resize(n);
    for (auto& d : out) {
      uint64_t bits = 0;
      U64(bits);
      std::memcpy(&d, &bits, sizeof d);
    }
    return true;
  }
  bool Bytes(std::string& out) {
    uint64_t n;
    if (!U64(n) || n > s_.size() - pos_) return false;
    out = s_.substr(pos_, n);
    pos_ += n;
    return true;
  }
  bool Skip(size_t n) {
    if (s_.size() - pos_ < n) return false;
    pos_ += n;
    return true;
  }
  bool AtEnd() const { return pos_ == s_.size(); }

 private:
  const std::string& s_;
  size_t pos_ = 0;
};

}  // namespace

std::string EncodeCheckpoint(const CheckpointEnvelope& envelope) {
  std::string out(kMagic, kMagicSize);
  PutU64(out, envelope.algorithm_state.size());
  out += envelope.algorithm_state;
  PutDoubles(out, envelope.nominal);
  PutDoubles(out, envelope.reference_point);
  return out;
}

absl::StatusOr<CheckpointEnvelope> DecodeCheckpoint(const std::string& bytes) {
  if (bytes.compare(0, kMagicSize, kMagic) != 0) {
    return absl::DataLossError("checkpoint: not a Sprung checkpoint (bad magic)");
  }
  Reader r(bytes);
  r.Skip(kMagicSize);
  CheckpointEnvelope e;
  if (!r.Bytes(e.algorithm_state) || !r.Doubles(e.nominal) || !r.Doubles(e.reference_point) ||
      !r.AtEnd()) {
    return absl::DataLossError("checkpoint: truncated or corrupt");
  }
  return e;
}

}  // namespace sprung::coordinator
