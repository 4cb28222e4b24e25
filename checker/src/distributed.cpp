// The MPI layer of a distributed sweep (see distributed.hpp).
//
// Messages are CBOR-encoded JSON (nlohmann::json::to_cbor), one per MPI
// message, tagged by kind:
//   worker -> 0: request {count}  (ask for that many instances; once, at start)
//                result {position, memory, report}  (one instance's report,
//                        as ReportCodec::write writes it; asks for one more instance)
//                error {message, input}
//                heartbeat {}  (nothing else sent for kHeartbeatInterval)
//   0 -> worker: work {position, family, size, name, graph}
//                no-work {}  (nothing more will come)
//                stop {}     (stop the searches in progress)
// Every send is non-blocking (MPI_Isend, its buffer kept until it
// completes), so that two ranks sending large messages to each other at once
// cannot block each other; both sides poll with MPI_Iprobe and sleep briefly
// when idle, since OpenMPI's blocking receive spins and would take a core
// from the searches on a machine shared by ranks. MPI errors are returned,
// not fatal (a send to a rank that died must not end rank 0 before it
// writes its report): a failed send counts as done.
#include "mrdfs/checker/distributed.hpp"

#include <mpi.h>

#include <fmt/format.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <exception>
#include <list>
#include <mutex>
#include <optional>
#include <thread>

#include "mrdfs/model/errors.hpp"

namespace mrdfs::checker::mpi {

using nlohmann::json;

namespace {

enum Tag : int { kRequest = 1, kWork, kNoWork, kResult, kError, kStop, kHeartbeat };

using Clock = std::chrono::steady_clock;

// Waits between polls while nothing arrives: from 50 us, doubling up to 2 ms,
// and back to 50 us as soon as something does. Each rank keeps instances in
// hand (distributed.hpp), so the latency costs no search time, and an idle
// rank costs little CPU (docs/distributed.md).
class Idle {
 public:
  void wait() {
    std::this_thread::sleep_for(pause_);
    pause_ = std::min(pause_ * 2, std::chrono::microseconds(2000));
  }
  void reset() { pause_ = std::chrono::microseconds(50); }

 private:
  std::chrono::microseconds pause_{50};
};

// Sends without blocking; keeps each message's bytes until MPI is done with them.
class Outbox {
 public:
  ~Outbox() { wait_all(); }

  void send(const json& message, int to, int tag) {
    Pending& p = pending_.emplace_back();
    p.to = to;
    p.bytes = json::to_cbor(message);
    MRDFS_INVARIANT(p.bytes.size() <= static_cast<std::size_t>(std::numeric_limits<int>::max()),
                    "an MPI message above 2 GiB");
    MPI_Isend(p.bytes.data(), static_cast<int>(p.bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD, &p.request);
    progress();
  }
  // Drops the messages MPI has sent.
  void progress() {
    for (auto it = pending_.begin(); it != pending_.end();) {
      int done = 0;
      MPI_Test(&it->request, &done, MPI_STATUS_IGNORE);
      it = done ? pending_.erase(it) : std::next(it);
    }
  }
  void wait_all() {
    for (Pending& p : pending_) MPI_Wait(&p.request, MPI_STATUS_IGNORE);
    pending_.clear();
  }
  // Stops waiting for the messages to a rank that no longer answers: they
  // may never complete, so their buffers are kept for the rest of the run.
  void abandon(int rank) {
    static std::list<Pending> kept;
    for (auto it = pending_.begin(); it != pending_.end();) {
      const auto next = std::next(it);
      if (it->to == rank) kept.splice(kept.end(), pending_, it);
      it = next;
    }
  }

 private:
  struct Pending {
    int to = 0;
    std::vector<std::uint8_t> bytes;
    MPI_Request request{};
  };
  std::list<Pending> pending_;  // a list: the buffers must not move
};

// Returns the next message for this rank if one has arrived.
std::optional<json> poll(MPI_Status& status) {
  int flag = 0;
  MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
  if (!flag) return std::nullopt;
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(count));
  MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return json::from_cbor(bytes);
}

// The graph's edges go in port order, as read_work reads them back.
json work_json(const SweepInstance& instance, std::uint64_t position) {
  json edges = json::array();
  for (const Edge& e : instance.graph.edges()) edges.push_back({e.u, e.v});
  return {{"position", position},
          {"family", instance.family},
          {"size", instance.size},
          {"name", instance.name},
          {"graph", {{"vertices", instance.graph.vertex_count()}, {"edges", edges}, {"root", instance.graph.root()}}},
          {"automorphisms", instance.automorphisms}};  // generators, as the feed computed them
}

// Reads an instance rank 0 sent (our own message: a broken one is a bug, and
// Graph::from_edges would say what is wrong with its graph).
SweepInstance read_work(const json& m) {
  SweepInstance out;
  out.family = m.at("family").get<std::string>();
  out.size = m.at("size").get<std::size_t>();
  out.name = m.at("name").get<std::string>();
  const json& g = m.at("graph");
  std::vector<Edge> edges;
  for (const json& e : g.at("edges")) edges.push_back({e.at(0).get<Vertex>(), e.at(1).get<Vertex>()});
  out.graph = Graph::from_edges(g.at("vertices").get<std::size_t>(), std::move(edges), g.at("root").get<Vertex>(),
                                "the instance rank 0 sent");
  out.automorphisms = m.at("automorphisms").get<std::vector<std::vector<Vertex>>>();
  return out;
}

}  // namespace

bool launched() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}

Session::Session() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  if (provided < MPI_THREAD_FUNNELED) {
    std::fprintf(stderr, "mrdfs: error: this MPI does not let worker threads run beside MPI (MPI_THREAD_FUNNELED)\n");
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
}

Session::~Session() { MPI_Finalize(); }

void Session::abort(int code) const {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::abort();  // MPI_Abort does not return
}

void Session::end(int code) const {
  if (!lost_) return;
  std::fflush(stdout);
  std::fflush(stderr);
  abort(code);
}

namespace {

// Waits for MPI requests by polling (Idle, above); throws RankLost after
// `timeout`, naming the ranks of the requests still open (`ranks`, parallel
// to the requests; empty for a collective, which names none).
void wait_polling(std::vector<MPI_Request>& requests, std::chrono::duration<double> timeout,
                  const std::vector<std::size_t>& ranks = {}) {
  Idle idle;
  const Clock::time_point start = Clock::now();
  while (true) {
    int done = 0;
    MPI_Testall(static_cast<int>(requests.size()), requests.data(), &done, MPI_STATUSES_IGNORE);
    if (done) return;
    if (Clock::now() - start > timeout) {
      std::string open;
      for (std::size_t i = 0; i < requests.size() && i < ranks.size(); ++i) {
        int complete = 0;
        MPI_Test(&requests[i], &complete, MPI_STATUS_IGNORE);
        if (!complete && open.find(fmt::format(" {},", ranks[i])) == std::string::npos)
          open += fmt::format(" {},", ranks[i]);
      }
      if (!open.empty()) open = " (still to answer: rank" + open.substr(0, open.size() - 1) + ")";
      throw RankLost(fmt::format("no answer from the other ranks in a layer exchange for {:.0f} s{}: a rank "
                                 "stopped, hung, or its node was lost (--rank-timeout)",
                                 timeout.count(), open));
    }
    idle.wait();
  }
}

class LayerExchange final : public Exchange {
 public:
  LayerExchange(const Session& session, std::chrono::duration<double> timeout)
      : rank_(static_cast<std::size_t>(session.rank())), ranks_(static_cast<std::size_t>(session.size())),
        timeout_(timeout) {
    MPI_Comm_dup(MPI_COMM_WORLD, &comm_);
  }
  ~LayerExchange() override { MPI_Comm_free(&comm_); }
  std::size_t rank() const override { return rank_; }
  std::size_t ranks() const override { return ranks_; }

  std::vector<Bytes> all_to_all(std::vector<Bytes> outgoing) override {
    MRDFS_INVARIANT(outgoing.size() == ranks_, "an exchange with a message per rank");
    std::vector<std::uint64_t> send(ranks_), receive(ranks_);
    for (std::size_t r = 0; r < ranks_; ++r) send[r] = r == rank_ ? 0 : outgoing[r].size();
    std::vector<MPI_Request> requests(1);
    MPI_Ialltoall(send.data(), 1, MPI_UINT64_T, receive.data(), 1, MPI_UINT64_T, comm_, &requests[0]);
    wait_polling(requests, timeout_);
    std::vector<Bytes> incoming(ranks_);
    incoming[rank_] = std::move(outgoing[rank_]);
    requests.clear();
    std::vector<std::size_t> peers;  // the rank of each request
    // Messages of at most kPiece bytes; those between two ranks arrive in order.
    constexpr std::uint64_t kPiece = std::uint64_t{1} << 30;
    for (std::size_t r = 0; r < ranks_; ++r) {
      if (r == rank_) continue;
      incoming[r].resize(receive[r]);
      for (std::uint64_t at = 0; at < receive[r]; at += kPiece) {
        MPI_Irecv(incoming[r].data() + at, static_cast<int>(std::min(kPiece, receive[r] - at)), MPI_BYTE,
                  static_cast<int>(r), 0, comm_, &requests.emplace_back());
        peers.push_back(r);
      }
      for (std::uint64_t at = 0; at < send[r]; at += kPiece) {
        MPI_Isend(outgoing[r].data() + at, static_cast<int>(std::min(kPiece, send[r] - at)), MPI_BYTE,
                  static_cast<int>(r), 0, comm_, &requests.emplace_back());
        peers.push_back(r);
      }
    }
    wait_polling(requests, timeout_, peers);
    return incoming;
  }

  std::vector<Bytes> all_gather(std::span<const std::uint8_t> mine) override {
    MRDFS_INVARIANT(mine.size() < (std::size_t{1} << 30), "a gathered message above 1 GiB");
    int size = static_cast<int>(mine.size());
    std::vector<int> sizes(ranks_), starts(ranks_);
    std::vector<MPI_Request> requests(1);
    MPI_Iallgather(&size, 1, MPI_INT, sizes.data(), 1, MPI_INT, comm_, &requests[0]);
    wait_polling(requests, timeout_);
    std::size_t total = 0;
    for (std::size_t r = 0; r < ranks_; ++r) {
      starts[r] = static_cast<int>(total);
      total += static_cast<std::size_t>(sizes[r]);
    }
    MRDFS_INVARIANT(total < (std::size_t{1} << 31), "gathered messages above 2 GiB");
    Bytes all(total);
    MPI_Iallgatherv(mine.data(), size, MPI_BYTE, all.data(), sizes.data(), starts.data(), MPI_BYTE, comm_,
                    &requests[0]);
    wait_polling(requests, timeout_);
    std::vector<Bytes> out(ranks_);
    for (std::size_t r = 0; r < ranks_; ++r)
      out[r].assign(all.begin() + starts[r], all.begin() + starts[r] + sizes[r]);
    return out;
  }

 private:
  std::size_t rank_, ranks_;
  std::chrono::duration<double> timeout_;
  MPI_Comm comm_{};
};

}  // namespace

std::unique_ptr<Exchange> layer_exchange(const Session& session, std::chrono::duration<double> rank_timeout) {
  return std::make_unique<LayerExchange>(session, rank_timeout);
}

std::function<void(SweepDispatch&)> coordinator(const Session& session, ReportCodec codec,
                                                std::function<void(std::uint64_t)> memory,
                                                std::chrono::duration<double> rank_timeout) {
  return [&session, codec = std::move(codec), memory = std::move(memory),
          rank_timeout](SweepDispatch& d) {
    const int size = session.size();
    struct Worker {
      std::uint64_t outstanding = 0;  // instances sent, reports not yet back
      bool told_done = false;
      bool lost = false;              // silent too long: given up
      std::uint64_t memory = 0;
      Clock::time_point heard;        // when it last sent anything
    };
    std::vector<Worker> workers(static_cast<std::size_t>(size));
    for (Worker& w : workers) w.heard = Clock::now();
    Outbox outbox;
    Idle idle;
    bool stop_sent = false;
    // Hands `to` one more instance, or tells it there are none.
    auto hand = [&](int to) {
      Worker& w = workers[static_cast<std::size_t>(to)];
      if (w.told_done || w.lost) return;
      SweepInstance instance;
      std::uint64_t position = 0;
      if (d.take(instance, position)) {
        outbox.send(work_json(instance, position), to, kWork);
        ++w.outstanding;
      } else {
        outbox.send(json::object(), to, kNoWork);
        w.told_done = true;
      }
    };
    auto owes = [](const Worker& w) { return !w.lost && (!w.told_done || w.outstanding > 0); };
    auto finished = [&] {
      for (int r = 1; r < size; ++r)
        if (owes(workers[static_cast<std::size_t>(r)])) return false;
      return true;
    };
    // Gives up on a rank that holds instances and has been silent too long
    // (distributed.hpp): once stopping, a live rank answers at once.
    auto give_up_on_silent = [&] {
      const Clock::time_point now = Clock::now();
      const std::chrono::duration<double> patience =
          stop_sent ? std::min<std::chrono::duration<double>>(rank_timeout, kStopPatience) : rank_timeout;
      for (int r = 1; r < size; ++r) {
        Worker& w = workers[static_cast<std::size_t>(r)];
        if (!owes(w) || now - w.heard <= patience) continue;
        w.lost = true;
        session.mark_lost();
        outbox.abandon(r);
        std::fprintf(stderr,
                     "mrdfs: rank %d has not answered for %.0f s (stopped, hung, or its node was lost): the %llu "
                     "instance%s it holds %s left out of the report, and the sweep stops\n",
                     r, std::chrono::duration<double>(now - w.heard).count(),
                     static_cast<unsigned long long>(w.outstanding), w.outstanding == 1 ? "" : "s",
                     w.outstanding == 1 ? "is" : "are");
        d.abandon("rank-lost");
      }
    };
    while (!finished()) {
      if (!stop_sent && d.stopping()) {
        for (int r = 1; r < size; ++r)
          if (!workers[static_cast<std::size_t>(r)].lost) outbox.send(json::object(), r, kStop);
        stop_sent = true;
      }
      give_up_on_silent();
      MPI_Status status;
      std::optional<json> m = poll(status);
      if (!m) {
        outbox.progress();
        idle.wait();
        continue;
      }
      idle.reset();
      const int from = status.MPI_SOURCE;
      Worker& w = workers[static_cast<std::size_t>(from)];
      if (w.lost) continue;  // too late: its instances are counted as not reached
      w.heard = Clock::now();
      switch (status.MPI_TAG) {
        case kRequest:
          for (std::uint64_t i = 0, n = m->at("count").get<std::uint64_t>(); i < n; ++i) hand(from);
          break;
        case kResult: {
          --w.outstanding;
          w.memory = m->at("memory").get<std::uint64_t>();
          if (memory) {
            std::uint64_t sum = 0;
            for (const Worker& other : workers) sum += other.memory;
            memory(sum);
          }
          SweepReport part = codec.read(m->at("report"), fmt::format("the report rank {} sent", from));
          d.finish(m->at("position").get<std::uint64_t>(), std::move(part));
          hand(from);
          break;
        }
        case kHeartbeat: break;
        case kError: {
          const std::string message = fmt::format("rank {}: {}", from, m->at("message").get<std::string>());
          if (m->at("input").get<bool>()) throw InputError(message);
          throw std::runtime_error(message);
        }
        default: MRDFS_UNREACHABLE("a message of unknown kind reached rank 0");
      }
    }
    // The ranks that answered are told there is no more; the lost ones are not waited for.
    for (int r = 1; r < size; ++r) {
      Worker& w = workers[static_cast<std::size_t>(r)];
      if (!w.lost && !w.told_done) {
        outbox.send(json::object(), r, kNoWork);
        w.told_done = true;
      }
    }
    outbox.wait_all();
  };
}

void serve(const Session& session, std::span<const Property* const> properties, const ReportCodec& codec,
           const SweepOptions& options, std::function<std::uint64_t()> memory) {
  MRDFS_INVARIANT(session.rank() != 0, "rank 0 coordinates; it does not serve");
  std::atomic<bool> stop{false};
  SweepOptions local = options;
  local.stop = &stop;
  local.coordinate = {};
  local.checkpoint = {};
  local.progress = {};
  local.resume = nullptr;

  // The instances handed to this rank, and what its threads made of them.
  std::mutex mutex;
  std::condition_variable work_ready;
  std::deque<std::pair<std::uint64_t, SweepInstance>> inbox;
  std::deque<std::pair<int, json>> results;  // tag, message
  bool closed = false;

  const std::size_t jobs = std::max<std::size_t>(1, options.jobs);
  std::vector<std::thread> threads;
  for (std::size_t j = 0; j < jobs; ++j)
    threads.emplace_back([&] {
      while (true) {
        std::pair<std::uint64_t, SweepInstance> item;
        {
          std::unique_lock<std::mutex> lock(mutex);
          work_ready.wait(lock, [&] { return closed || !inbox.empty(); });
          if (inbox.empty()) return;
          item = std::move(inbox.front());
          inbox.pop_front();
        }
        std::pair<int, json> result;
        try {
          const SweepReport part = search_instance(item.second, item.first, properties, local);
          result = {kResult, {{"position", item.first}, {"report", codec.write(part)}}};
        } catch (const InputError& e) {
          result = {kError, {{"message", e.what()}, {"input", true}}};
        } catch (const std::exception& e) {
          result = {kError, {{"message", e.what()}, {"input", false}}};
        }
        std::lock_guard<std::mutex> lock(mutex);
        results.push_back(std::move(result));
      }
    });

  Outbox outbox;
  Idle idle;
  outbox.send({{"count", 2 * jobs}}, 0, kRequest);
  Clock::time_point sent = Clock::now();  // the last message to rank 0
  std::uint64_t in_flight = 0;
  bool no_more = false;
  while (!(no_more && in_flight == 0)) {
    bool busy = false;
    if (Clock::now() - sent >= kHeartbeatInterval) {
      outbox.send(json::object(), 0, kHeartbeat);
      sent = Clock::now();
    }
    if (options.stop && options.stop->load()) stop = true;
    MPI_Status status;
    if (std::optional<json> m = poll(status)) {
      busy = true;
      switch (status.MPI_TAG) {
        case kWork: {
          SweepInstance instance = read_work(*m);
          {
            std::lock_guard<std::mutex> lock(mutex);
            inbox.emplace_back(m->at("position").get<std::uint64_t>(), std::move(instance));
          }
          work_ready.notify_one();
          ++in_flight;
          break;
        }
        case kNoWork: no_more = true; break;
        case kStop: stop = true; break;
        default: MRDFS_UNREACHABLE("a message of unknown kind reached a worker rank");
      }
    }
    std::deque<std::pair<int, json>> ready;
    {
      std::lock_guard<std::mutex> lock(mutex);
      ready.swap(results);
    }
    for (auto& [tag, message] : ready) {
      if (tag == kResult) message["memory"] = memory ? memory() : 0;
      outbox.send(message, 0, tag);
      sent = Clock::now();
      --in_flight;
      busy = true;
    }
    if (busy) {
      idle.reset();
    } else {
      outbox.progress();
      idle.wait();
    }
  }
  {
    std::lock_guard<std::mutex> lock(mutex);
    closed = true;
  }
  work_ready.notify_all();
  for (std::thread& t : threads) t.join();
  outbox.wait_all();
}

}  // namespace mrdfs::checker::mpi
