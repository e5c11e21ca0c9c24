// The hash cablenet records (io/run_metadata.hpp) is the standard 64-bit FNV-1a: the published
// test vectors of Fowler, Noll and Vo, and the checkpoint format that changed with it.
#include <catch2/catch.hpp>

#include "io/checkpoint.hpp"
#include "io/run_metadata.hpp"

TEST_CASE("fnv1a64 is the standard FNV-1a 64 (offset basis 14695981039346656037)", "[unit]") {
  CHECK(cablenet::kFnv1a64Offset == 14695981039346656037ull);
  CHECK(cablenet::fnv1a64_hex("") == "cbf29ce484222325");  // the offset basis itself
  CHECK(cablenet::fnv1a64_hex("a") == "af63dc4c8601ec8c");
  CHECK(cablenet::fnv1a64_hex("foobar") == "85944171f73967e8");
  // Continued hashing (checkpoint-tracks.bin is hashed as it is appended to) equals the whole.
  CHECK(cablenet::fnv1a64("bar", cablenet::fnv1a64("foo")) == cablenet::fnv1a64("foobar"));
}

TEST_CASE("a checkpoint of format version 3 (the old hash) is refused naming both versions", "[unit]") {
  std::string bytes = cablenet::encode_checkpoint(cablenet::RunCheckpoint{});
  CHECK(cablenet::decode_checkpoint(bytes, "new").version.empty());  // this version reads back
  bytes[8] = 3;                                                      // the uint32 after "CBLNCKPT"
  CHECK_THROWS_WITH(cablenet::decode_checkpoint(bytes, "old.bin"),
                    Catch::Contains("old.bin: checkpoint format version 3, this cablenet reads version " +
                                    std::to_string(cablenet::kCheckpointVersion)));
}
