// The wire format and the CURVE key files on their own, without a socket.
#include "common/transport/protocol.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "common/transport/curve_keys.h"

namespace evosig::transport {
namespace {

TEST(Protocol, AnEnvelopeRoundTrips) {
  v1::Envelope e = MakeEnvelope();
  EXPECT_EQ(e.protocol_version(), kProtocolVersion);
  e.mutable_task()->set_task_id(42);
  e.mutable_task()->add_removed_legs(1);
  const zmq::message_t frame = Pack(e);
  std::string error;
  const auto back = Unpack(frame, error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(back->task().task_id(), 42u);
  EXPECT_EQ(back->task().removed_legs(0), 1u);
  EXPECT_EQ(VersionMismatch(*back), "");
}

TEST(Protocol, BadFramesAreRefusedWithAReason) {
  std::string error;
  const std::string garbage = "\xff\xff\xff\x0f not a protobuf";
  EXPECT_FALSE(Unpack(zmq::message_t(garbage.data(), garbage.size()), error));
  EXPECT_FALSE(error.empty());
  error.clear();
  EXPECT_FALSE(Unpack(Pack(MakeEnvelope()), error));  // no body
  EXPECT_FALSE(error.empty());
  v1::Envelope old = MakeEnvelope();
  old.set_protocol_version(kProtocolVersion + 1);
  old.mutable_heartbeat();
  EXPECT_NE(VersionMismatch(old), "");
}

TEST(CurveKeys, PairsWriteReadAndMatch) {
  const auto pair = GenerateCurveKeyPair();
  EXPECT_EQ(pair.public_key.size(), 40u);
  EXPECT_EQ(PublicKeyOf(pair.secret_key), pair.public_key);
  const auto dir = std::filesystem::temp_directory_path() / ("evosig_keys_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  WriteKeyPair(dir / "worker", pair);
  EXPECT_EQ(ReadKeyFile(dir / "worker.pub"), pair.public_key);
  EXPECT_EQ(ReadKeyFile(dir / "worker.key"), pair.secret_key);
  struct stat info {};
  ASSERT_EQ(stat((dir / "worker.key").c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0600u);  // the secret is private
  std::ofstream(dir / "bad.pub") << "short";
  EXPECT_THROW(ReadKeyFile(dir / "bad.pub"), KeyError);
  EXPECT_THROW(ReadKeyFile(dir / "missing.pub"), KeyError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace evosig::transport
