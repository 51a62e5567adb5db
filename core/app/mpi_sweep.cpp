// The MPI path of `railcar sweep` (core/app/mpi_sweep.hpp). Only the main
// thread of a rank calls MPI (MPI_THREAD_FUNNELED); the case threads do not.
#include "core/app/mpi_sweep.hpp"

#include <mpi.h>

#include <algorithm>
#include <climits>
#include <cstddef>
#include <cstdio>
#include <exception>
#include <memory>
#include <mutex>
#include <stdexcept>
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

  // 2. This rank's cases, a contiguous block (rank r: cases [r N / R, (r + 1) N / R)),
  // so that it loads about P / R of the P grid points, not all of them; its
  // grid points loaded (each checked as one process checks them all).
  std::vector<size_t> mine;
  if (!failure) {
    const size_t n = plan->size(), r = static_cast<size_t>(rank), nr = static_cast<size_t>(ranks);
    for (size_t i = r * n / nr; i < (r + 1) * n / nr; ++i) mine.push_back(i);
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

  // 3. The cases in rounds, each round's rows (and with --case-outputs its cases'
  // files, core/app/case_files.hpp) then gathered as bytes on rank 0, which
  // writes the files as one process does (write_case_files) and prints: no
  // shared file system. Without --case-outputs one round (a row is about 1 kB);
  // with it, `jobs` cases per rank and round, so that a rank holds no more
  // than its threads' cases' files, and rank 0 at most R x jobs cases' files.
  const size_t chunk = o.case_outputs ? jobs : std::max<size_t>(1, mine.size());
  const int rounds = max_over_ranks(static_cast<int>((mine.size() + chunk - 1) / chunk));
  std::vector<SweepRow> gathered;    // rank 0: every rank's rows so far
  std::exception_ptr root_failure;  // rank 0: bytes that are not rows (raised once every rank is done)
  int signal = 0;
  for (int round = 0; round < rounds && signal == 0; ++round) {
    const size_t from = std::min(mine.size(), static_cast<size_t>(round) * chunk), to = std::min(mine.size(), from + chunk);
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
    signal = max_over_ranks(stop_signal());  // a stopped rank stops every rank after this round
    const std::string all_rows = gather_bytes(rows, root);
    const std::string all_files = o.case_outputs ? gather_bytes(files, root) : std::string();
    if (!root || root_failure) continue;
    try {
      const size_t first = gathered.size();
      for (SweepRow& r : rows_from_bytes(all_rows)) gathered.push_back(std::move(r));
      for (const CaseFiles& f : case_files_from_bytes(all_files)) {
        auto row = std::find_if(gathered.begin() + static_cast<std::ptrdiff_t>(first), gathered.end(),
                                [&](const SweepRow& r) { return r.index == f.index; });
        if (row == gathered.end()) throw std::runtime_error("case files without their row (case " + std::to_string(f.index) + ")");
        if (out) write_case_files(*plan, *row, f, *out);
      }
    } catch (...) {
      root_failure = std::current_exception();
    }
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
