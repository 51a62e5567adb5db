// The MPI path of `railcar sweep` (core/app/mpi_sweep.hpp). Only the main
// thread of a rank calls MPI (MPI_THREAD_FUNNELED); the case threads do not.
#include "core/app/mpi_sweep.hpp"

#include <mpi.h>

#include <algorithm>
#include <climits>
#include <cstddef>
#include <cstdio>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string_view>
#include <thread>

#include "core/app/exit_codes.hpp"
#include "core/app/stop_signals.hpp"

namespace railcar {

namespace {

/// MPI_Init_thread / MPI_Finalize, also when the sweep throws (every rank
/// must finalise, or mpirun reports the job as aborted).
struct MpiSession {
  MpiSession() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  }
  ~MpiSession() { MPI_Finalize(); }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
};

int world_rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int world_size() {
  int n = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

/// The ranks on this node (sharing its memory): the threads a rank takes by
/// default are the node's hardware threads divided among them.
int node_ranks() {
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  int n = 1;
  MPI_Comm_size(node, &n);
  MPI_Comm_free(&node);
  return n;
}

int max_over_ranks(int v) {
  int m = 0;
  MPI_Allreduce(&v, &m, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return m;
}

int from_root(int v) {
  MPI_Bcast(&v, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return v;
}

/// Every rank's bytes, concatenated in rank order, on rank 0 (empty elsewhere).
std::string gather_bytes(const std::string& mine, bool root) {
  if (mine.size() > static_cast<size_t>(INT_MAX))
    throw std::runtime_error("a rank's sweep rows exceed 2 GB (MPI_Gatherv counts are int): use more ranks");
  const int n = static_cast<int>(mine.size());
  std::vector<int> counts(root ? static_cast<size_t>(world_size()) : 0), displs(counts.size());
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::string all;
  if (root) {
    long long total = 0;
    for (size_t r = 0; r < counts.size(); ++r) {
      displs[r] = static_cast<int>(total);
      total += counts[r];
    }
    if (total > INT_MAX) throw std::runtime_error("the sweep's rows exceed 2 GB (MPI_Gatherv displacements are int)");
    all.resize(static_cast<size_t>(total));
  }
  MPI_Gatherv(mine.data(), n, MPI_BYTE, all.data(), counts.data(), displs.data(), MPI_BYTE, 0, MPI_COMM_WORLD);
  return all;
}

/// Every rank's bytes to rank 0 one rank at a time (rank order), each handed
/// to `take` there before the next is received, so that rank 0 holds one
/// rank's bytes at a time, not all of them; in pieces of 1 GB (MPI counts are int).
void to_root_in_turn(const std::string& mine, bool root, const std::function<void(std::string_view)>& take) {
  constexpr size_t kPiece = size_t{1} << 30;
  constexpr int kTag = 15;
  if (!root) {
    const uint64_t n = mine.size();
    MPI_Send(&n, 1, MPI_UINT64_T, 0, kTag, MPI_COMM_WORLD);
    for (size_t at = 0; at < mine.size(); at += kPiece)
      MPI_Send(mine.data() + at, static_cast<int>(std::min(kPiece, mine.size() - at)), MPI_BYTE, 0, kTag, MPI_COMM_WORLD);
    return;
  }
  take(mine);
  std::string theirs;
  for (int r = 1; r < world_size(); ++r) {
    uint64_t n = 0;
    MPI_Recv(&n, 1, MPI_UINT64_T, r, kTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    theirs.resize(static_cast<size_t>(n));
    for (size_t at = 0; at < theirs.size(); at += kPiece)
      MPI_Recv(theirs.data() + at, static_cast<int>(std::min(kPiece, theirs.size() - at)), MPI_BYTE, r, kTag,
               MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    take(theirs);
  }
}

}  // namespace

bool mpi_launched() { return mpi_launch_size() > 0; }

int mpi_sweep_main(const SweepOptions& given) {
  MpiSession session;
  const int rank = world_rank(), ranks = world_size();
  const bool root = rank == 0;
  SweepOptions o = given;
  if (!root) o.quiet = true;  // only rank 0 prints
  const std::atomic<bool>& stop = install_stop_handlers();

  // 1. The plan, on rank 0 first: it compiles the first grid point's kernel
  // into the cache (core/kernel/compiled_kernel.cpp) and the other ranks then
  // find it there. Bad input fails rank 0, which says so; every rank then exits alike.
  std::unique_ptr<SweepPlan> plan;
  std::unique_ptr<StagedOutput> out;
  std::exception_ptr failure;
  int code = kExitCompleted;
  auto guarded = [&](const auto& step) {
    try {
      step();
    } catch (const BadInput&) {
      failure = std::current_exception();
      code = kExitBadInput;
    } catch (const Interrupted&) {  // a stop signal while planning (mpirun forwards it to every rank)
      failure = std::current_exception();
      code = interrupted_exit_code();
    } catch (...) {
      failure = std::current_exception();
      code = kExitInternal;
    }
  };
  auto plan_here = [&] {
    plan = std::make_unique<SweepPlan>(o, false);  // only the first grid point: the others as this rank needs them
    if (root && !o.out.empty()) out = std::make_unique<StagedOutput>(o.out, o.force);
  };
  if (root) guarded(plan_here);
  if (const int root_code = from_root(code); root_code != kExitCompleted) {
    if (failure) std::rethrow_exception(failure);  // rank 0: printed by railcar_main as for one process
    return root_code;
  }
  if (!root) guarded(plan_here);

  // 2. This rank's cases, a contiguous block of the grid-point-major order
  // (SweepPlan::track_major; rank r: its places [r N / R, (r + 1) N / R)), so
  // that it loads about P / R of the P grid points (seeds included), and makes
  // about that share of the tracks, not all of them; its grid points loaded
  // (each checked as one process checks them all).
  std::vector<size_t> mine;
  if (!failure) {
    const size_t n = plan->size(), r = static_cast<size_t>(rank), nr = static_cast<size_t>(ranks);
    const std::vector<size_t> order = plan->run_order();
    for (size_t i = r * n / nr; i < (r + 1) * n / nr; ++i) mine.push_back(order[i]);
    guarded([&] { plan->load_cases(mine); });
  }
  // A rank whose plan failed says so itself (its share of the grid has the bad point).
  if (const int worst = max_over_ranks(code); worst != kExitCompleted) {
    if (failure) std::rethrow_exception(failure);
    if (root) std::fprintf(stderr, "railcar: error: another MPI rank could not plan its share of the sweep (its message above)\n");
    return worst;
  }
  unsigned jobs = o.jobs ? o.jobs
                         : std::max(1u, std::thread::hardware_concurrency() / static_cast<unsigned>(node_ranks()));
  jobs = std::max(1u, std::min<unsigned>(jobs, static_cast<unsigned>(std::max<size_t>(1, mine.size()))));
  Progress progress("sweep (rank 0's cases)", o.quiet);

  // 3. The cases in rounds. After each, its rows are gathered as bytes on rank
  // 0, and with --case-outputs its cases' files (core/app/case_files.hpp) come
  // to rank 0 one rank at a time, which writes them as one process does
  // (write_case_files): no shared file system. Without --case-outputs one
  // round (a row is about 1 kB). With it, the first round is `jobs` cases per
  // rank, the next as many as make about kRoundBytes of files at the rank's
  // bytes per case so far (at least `jobs`), so that a rank holds about
  // kRoundBytes (or its threads' cases, if more) and rank 0 twice that.
  constexpr size_t kRoundBytes = size_t{64} << 20;
  size_t chunk = o.case_outputs ? jobs : std::max<size_t>(1, mine.size());
  std::vector<SweepRow> gathered;          // rank 0: every rank's rows so far
  std::vector<size_t> where;               // rank 0: case index -> its row in `gathered`
  std::exception_ptr root_failure;         // rank 0: bytes that are not rows (raised once every rank is done)
  if (root) where.assign(plan->size(), SIZE_MAX);
  int signal = 0;
  for (size_t from = 0, more = 1; more && signal == 0;) {
    const size_t to = std::min(mine.size(), from + chunk);
    const std::vector<size_t> block(mine.begin() + static_cast<std::ptrdiff_t>(from), mine.begin() + static_cast<std::ptrdiff_t>(to));
    std::string files;
    std::mutex files_mutex;
    CaseFilesSink sink;
    if (o.case_outputs)
      sink = [&](SweepRow&, CaseFiles&& f) {
        std::lock_guard<std::mutex> lock(files_mutex);
        append_case_files_bytes(files, f);
      };
    std::string rows;
    for (const SweepRow& r : run_sweep_cases(*plan, block, jobs, &stop, &progress, sink, from, mine.size()))
      append_row_bytes(rows, r);
    if (!block.empty() && !files.empty())
      chunk = std::max<size_t>(jobs, kRoundBytes / std::max<size_t>(1, files.size() / block.size()) / jobs * jobs);
    from = to;
    signal = max_over_ranks(stop_signal());  // a stopped rank stops every rank after this round
    more = static_cast<size_t>(max_over_ranks(from < mine.size()));
    const std::string all_rows = gather_bytes(rows, root);
    if (root && !root_failure) {
      try {
        for (SweepRow& r : rows_from_bytes(all_rows)) {
          if (r.index >= where.size()) throw std::runtime_error("sweep row " + std::to_string(r.index) + " is not one of the plan's cases");
          where[r.index] = gathered.size();
          gathered.push_back(std::move(r));
        }
      } catch (...) {
        root_failure = std::current_exception();
      }
    }
    if (!o.case_outputs) continue;
    to_root_in_turn(files, root, [&](std::string_view bytes) {
      if (root_failure) return;
      try {
        for (const CaseFiles& f : case_files_from_bytes(bytes)) {
          if (f.index >= where.size() || where[f.index] == SIZE_MAX)
            throw std::runtime_error("case files without their row (case " + std::to_string(f.index) + ")");
          if (out) write_case_files(*plan, gathered[where[f.index]], f, *out);
        }
      } catch (...) {
        root_failure = std::current_exception();
      }
    });
  }
  progress.finish();
  if (root && !root_failure) {
    try {
      const std::vector<SweepRow> ordered = rows_in_case_order(*plan, std::move(gathered));
      code = finish_sweep(*plan, ordered, out.get(), signal != 0, {jobs, ranks});
      if (signal != 0 && stop_signal() == 0) code = 128 + signal;  // another rank was stopped
    } catch (...) {
      root_failure = std::current_exception();
    }
  }
  code = from_root(root_failure ? kExitInternal : code);
  if (root_failure) std::rethrow_exception(root_failure);  // printed by railcar_main
  return code;
}

}  // namespace railcar
