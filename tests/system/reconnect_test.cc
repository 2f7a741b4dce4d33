// A worker's reconnection through the real worker binary, against a master played by the test (a
// ROUTER socket of its own): a worker whose socket is in a long backoff still finds a master that
// appears in the middle of it, on that same socket.
#include <gtest/gtest.h>

#include <zmq.hpp>

#include "common/transport/protocol.h"
#include "tests/support/process.h"
#include "tests/support/smoke_run.h"

namespace evosig {
namespace {

using namespace evosig::testing;

// A loopback endpoint nothing listens on (ZeroMQ picks the port; the socket is closed again).
std::string FreeLoopbackEndpoint(zmq::context_t& context) {
  zmq::socket_t probe(context, zmq::socket_type::router);
  probe.bind("tcp://127.0.0.1:*");
  return probe.get(zmq::sockopt::last_endpoint);
}

TEST(ReconnectTest, AWorkerFindsAMasterThatAppearsInTheMiddleOfItsLongestBackoff) {
  zmq::context_t context(1);
  const std::string endpoint = FreeLoopbackEndpoint(context);
  const auto out = std::filesystem::path(::testing::TempDir()) / "reconnect-worker.out";
  std::filesystem::remove(out);
  Process worker({kWorker, "--connect", endpoint, "--max-silence", "600"}, out.string());

  // No master: fresh sockets 1, 2, 4, 8, 16 s apart, then one that is to live 32 s.
  const std::string reconnecting = "reconnecting (next attempt in ";
  ASSERT_TRUE(WaitUntil([&] { return ReadFile(out).find(reconnecting + "32000 ms") != std::string::npos; },
                        std::chrono::seconds(300)))
      << ReadFile(out);
  const std::size_t attempts = CountInFile(out, reconnecting);
  // Let that socket age 20 s before the master appears: ZeroMQ's retries inside it had been 1, 2, 4,
  // 8 and 16 s apart (the next one after 31 s), which kept a worker from a restarted master until
  // its next fresh socket; now they are 1-2 s apart all the socket's life.
  std::this_thread::sleep_for(std::chrono::seconds(20));
  zmq::socket_t master(context, zmq::socket_type::router);
  master.set(zmq::sockopt::linger, 0);
  master.bind(endpoint);

  zmq::message_t routing_id, frame;
  bool hello = false;
  ASSERT_TRUE(WaitUntil(
      [&] {
        while (!hello && master.recv(routing_id, zmq::recv_flags::dontwait)) {
          (void)master.recv(frame);
          std::string error;
          const auto envelope = transport::Unpack(frame, error);
          hello = envelope && envelope->has_hello();
        }
        return hello;
      },
      std::chrono::seconds(120)))
      << ReadFile(out);
  // The hello came on the socket that was open when the master appeared, not on a fresh one.
  EXPECT_EQ(CountInFile(out, reconnecting), attempts) << ReadFile(out);

  auto welcome = transport::MakeEnvelope();
  welcome.mutable_welcome()->set_heartbeat_interval_ms(1000);
  welcome.mutable_welcome()->set_liveness(5);
  auto shutdown = transport::MakeEnvelope();
  shutdown.mutable_shutdown()->set_reason("the test is over");
  for (const auto* envelope : {&welcome, &shutdown}) {
    master.send(zmq::buffer(routing_id.to_string()), zmq::send_flags::sndmore);
    master.send(transport::Pack(*envelope), zmq::send_flags::none);
  }
  EXPECT_EQ(worker.Wait(std::chrono::seconds(60)), 0) << ReadFile(out);
  const std::string log = ReadFile(out);
  EXPECT_NE(log.find("registered with the master"), std::string::npos) << log;
  EXPECT_NE(log.find("the master asked this worker to stop: the test is over"), std::string::npos) << log;
}

}  // namespace
}  // namespace evosig
