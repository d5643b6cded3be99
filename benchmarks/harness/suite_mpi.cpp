#include "benchmarks/harness/suite_mpi.hpp"

#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "core/parallel/mpi_wire.hpp"

namespace ismc::bench {
namespace {

constexpr int kTagReady = 301;  // worker -> 0: the run it finished (if any), ready for the next
constexpr int kTagRun = 302;    // 0 -> worker: the next run, or stop

void put_run(mpi::Packer& p, const SuiteRun& r) {
  p.put(static_cast<std::uint64_t>(r.problem));
  p.put(static_cast<std::uint64_t>(r.designer));
  p.put(r.seed);
  p.put(static_cast<std::uint64_t>(r.k));
}

SuiteRun get_run(mpi::Unpacker& u) {
  SuiteRun r;
  r.problem = u.u64();
  r.designer = u.u64();
  r.seed = u.u64();
  r.k = u.u64();
  return r;
}

// Rank 0's second thread: answer every worker until each has been told to stop. `next` is the
// index of the next pending run, shared with rank 0's own loop.
void dispatch(const std::vector<SuiteRun>& runs, std::atomic<std::size_t>& next,
              const RunStore& store, std::mutex& store_mutex, std::exception_ptr& failure) {
  int working = mpi::size() - 1;
  while (working > 0) {
    const MPI_Status st = mpi::probe(MPI_ANY_SOURCE, kTagReady, MPI_COMM_WORLD, 20000);
    const std::vector<char> msg = mpi::receive(st);
    mpi::Unpacker u(msg.data(), msg.size());
    if (u.u64() == 1) {  // it finished a run: store it
      const SuiteRun r = get_run(u);
      SuiteRunOutput o;
      o.history_csv = u.string();
      o.result_json = u.string();
      o.fitness = u.f64();
      o.wall_time = u.f64();
      try {
        std::lock_guard<std::mutex> lock(store_mutex);
        store(r, o);
      } catch (...) {
        if (!failure) failure = std::current_exception();
        next = runs.size();  // hand out nothing more
      }
    }
    const std::size_t i = next++;
    mpi::Packer reply;
    reply.put(static_cast<std::uint64_t>(i < runs.size()));
    if (i < runs.size())
      put_run(reply, runs[i]);
    else
      --working;
    mpi::send(reply, st.MPI_SOURCE, kTagRun);
  }
}

}  // namespace

SuiteScheduler mpi_suite_scheduler(const std::string& out, bool progress) {
  return [out, progress](const SuiteSpec& spec, const std::vector<SuiteRun>& runs,
                         const RunStore& store) {
    std::atomic<std::size_t> next{0};
    std::mutex store_mutex;
    std::exception_ptr failure;  // of a store on the dispatch thread
    int level = MPI_THREAD_SINGLE;
    MPI_Query_thread(&level);
    if (level < MPI_THREAD_SERIALIZED) {  // no second thread may call MPI: rank 0 only hands out
      dispatch(runs, next, store, store_mutex, failure);
      if (failure) std::rethrow_exception(failure);
      return;
    }
    std::thread dispatcher(dispatch, std::cref(runs), std::ref(next), std::cref(store),
                           std::ref(store_mutex), std::ref(failure));
    std::exception_ptr own;
    try {
      for (std::size_t i; (i = next++) < runs.size();) {
        const SuiteRunOutput o = execute_run(spec, out, runs[i], progress);
        std::lock_guard<std::mutex> lock(store_mutex);
        store(runs[i], o);
      }
    } catch (...) {
      own = std::current_exception();
      next = runs.size();  // the others finish their current run, then stop
    }
    dispatcher.join();
    if (own) std::rethrow_exception(own);
    if (failure) std::rethrow_exception(failure);
  };
}

void serve_suite_runs(const SuiteSpec& spec, const std::string& out) {
  mpi::Packer ready;
  ready.put(std::uint64_t{0});  // nothing finished yet
  for (;;) {
    mpi::send(ready, 0, kTagReady);
    const std::vector<char> msg = mpi::receive(mpi::probe(0, kTagRun));
    mpi::Unpacker u(msg.data(), msg.size());
    if (u.u64() == 0) return;  // stop
    const SuiteRun r = get_run(u);
    const SuiteRunOutput o = execute_run(spec, out, r, false);
    ready = mpi::Packer();
    ready.put(std::uint64_t{1});
    put_run(ready, r);
    ready.put(o.history_csv);
    ready.put(o.result_json);
    ready.put(o.fitness);
    ready.put(o.wall_time);
  }
}

}  // namespace ismc::bench
