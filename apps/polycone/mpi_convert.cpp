// `mpirun -n P polycone convert --method rs`: the reverse-search tree shared among the ranks
// (subtree_search.hpp), by one of two schemes.
//
// Up to kLeadWorks ranks, work stealing: every rank walks, rank 0 included, and a job is a
// whole subtree (or a node's remaining children), with no budget. Rank 0 starts at the root;
// whenever a rank is idle and no job waits, a busy walk gives the unexplored children of the
// shallowest node of its path away (SubtreeSplit: rank 0's own walk at once, another rank's
// when rank 0 asks it). Every walk polls for such requests every few nodes (MPI_Iprobe), so
// no rank waits for another's job to end, and the jobs are few and large (a handful per
// rank: their paths from the root cost nothing to speak of).
//
// Past kLeadWorks ranks, mplrs's scheme (Avis and Jordan, "mplrs: A scalable parallel
// vertex/facet enumeration code", Math. Prog. Comp. 10, 2018): rank 0 only leads, keeping
// the list L of unexplored subtrees and handing them out. Each job is the subtree under one
// basis of L with a budget of kBases nodes (mplrs's maxc); the piece's frontier (the
// children it did not enter) goes back to L. While L is long (more than kLong jobs per rank,
// mplrs's lmax), the budget is kScale times larger (mplrs's scale), so that the jobs run
// long and the messages stay few. Each other rank holds up to two jobs (one running, one
// waiting), so that it never waits for rank 0.
//
// Either way the pieces come back in any order and the conversion merges them into the
// bytes of one run. An error on any rank (a limit, the time limit, Ctrl-C) stops the
// hand-outs (and, stealing, abandons the other walks); once every job is back, rank 0
// tells the others to stop and throws it. With POLYCONE_MPI_PROFILE set in the environment,
// each rank writes to the standard error its jobs, bases, processor seconds and the
// seconds it waited for work (for bench/mpi).
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <deque>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "mpi_share.hpp"
#include "polycone/core/errors.hpp"

#ifdef POLYCONE_HAVE_MPI
#include <mpi.h>
#endif

namespace polycone::cli {

#ifdef POLYCONE_HAVE_MPI

namespace {

constexpr std::size_t kBases = 50;  // a job's nodes (mplrs: maxc 50)
// While L is long: kBases * kScale. mplrs's scale is 100, for trees of hours; on trees of
// seconds such jobs are a sixteenth of the tree, and the last ones run alone: 10 keeps 32
// to 64 ranks near linear in the simulation of the 8-cube's tree (bench/mpi/simulate.py).
constexpr std::size_t kScale = 10;
constexpr std::size_t kLong = 3;       // L is long past kLong jobs per rank (mplrs: lmax 3)
constexpr int kPerRank = 2;            // jobs held by a rank: one running, one waiting
constexpr std::size_t kLeadWorks = 4;  // up to 4 ranks, work stealing; beyond, rank 0 leads
// Stealing: a rank that had nothing to give is asked again after this long.
constexpr std::chrono::microseconds kAskAgain{1000};

enum Tag : int { kJob = 1, kStop = 2, kResult = 3, kSplit = 4, kGive = 5, kAbandon = 6 };

// Thrown by a split hook to abandon a walk (another rank failed).
struct Abandoned {};

double processor_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// A rank's counts (POLYCONE_MPI_PROFILE).
struct Profile {
  std::size_t jobs = 0, bases = 0, given = 0;
  double waited = 0;  // wall seconds waiting for a message with nothing to do
  void write(int rank) const {
    if (std::getenv("POLYCONE_MPI_PROFILE") == nullptr) return;
    std::fprintf(stderr,
                 "mpi rank %d: %zu jobs, %zu bases, %zu parts given away, %.3f s waited, "
                 "%.3f processor s\n",
                 rank, jobs, bases, given, waited, processor_seconds());
  }
};

// A job: the budget, whether it has `from` and its value, then the basis.
std::vector<std::uint32_t> job_message(const SearchJob& job, const SubtreeBudget& budget) {
  std::vector<std::uint32_t> m = {static_cast<std::uint32_t>(budget.max_bases),
                                  static_cast<std::uint32_t>(budget.max_depth), job.from ? 1U : 0U,
                                  job.from.value_or(0)};
  m.insert(m.end(), job.basis.begin(), job.basis.end());
  return m;
}

SearchJob job_of(const std::vector<std::uint32_t>& m) {
  SearchJob job{SearchBasis(m.begin() + 4, m.end()), std::nullopt};
  if (m[2] != 0) job.from = m[3];
  return job;
}

std::vector<std::uint32_t> receive_words(const MPI_Status& probed) {
  int count = 0;
  MPI_Get_count(&probed, MPI_UNSIGNED, &count);
  std::vector<std::uint32_t> m(static_cast<std::size_t>(count));
  MPI_Recv(m.data(), count, MPI_UNSIGNED, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return m;
}

void send_words(const std::vector<std::uint32_t>& m, int to, int tag) {
  MPI_Send(m.data(), static_cast<int>(m.size()), MPI_UNSIGNED, to, tag, MPI_COMM_WORLD);
}
// A piece as text: "bases pivots arithmetic frontier-count rays-length\n", each frontier
// basis as "k b1 ... bk\n", then the rays' bytes.
std::string encode_piece(const SubtreePiece& p) {
  std::ostringstream out;
  out << p.bases << ' ' << p.pivots << ' ' << static_cast<int>(p.arithmetic) << ' '
      << p.frontier.size() << ' ' << p.rays.size() << '\n';
  for (const SearchBasis& b : p.frontier) {
    out << b.size();
    for (const std::uint32_t v : b) out << ' ' << v;
    out << '\n';
  }
  out << p.rays;
  return out.str();
}

SubtreePiece decode_piece(const std::string& text) {
  std::istringstream in(text);
  SubtreePiece p;
  int arithmetic = 0;
  std::size_t frontier = 0, rays = 0;
  in >> p.bases >> p.pivots >> arithmetic >> frontier >> rays;
  p.arithmetic = static_cast<ArithmeticUsed>(arithmetic);
  p.frontier.resize(frontier);
  for (SearchBasis& b : p.frontier) {
    std::size_t k = 0;
    in >> k;
    b.resize(k);
    for (std::uint32_t& v : b) in >> v;
  }
  in.get();  // the newline before the rays
  const auto at = static_cast<std::size_t>(in.tellg());
  if (!in || at + rays != text.size())
    throw std::runtime_error("a rank's piece of the reverse-search tree is truncated");
  p.rays = text.substr(at);
  return p;
}

void send_text(const std::string& text, int to, int tag) {
  if (text.size() > 0x7fffffffU)
    throw LimitError("a piece of the reverse-search tree passes 2 GB, MPI's count limit");
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

std::string receive_text(const MPI_Status& probed) {
  int length = 0;
  MPI_Get_count(&probed, MPI_CHAR, &length);
  std::string text(static_cast<std::size_t>(length), '\0');
  MPI_Recv(text.data(), length, MPI_CHAR, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return text;
}

// Waits for a message (from `from`, or any rank) without spinning a core for long: MPI's
// blocking calls poll, and a rank waiting on a busy machine would take a core from the
// others. For kSpin it probes, yielding the core between probes (a stolen job usually
// comes within a fraction of a millisecond), then sleeps 200 us between probes. `each` runs
// between the probes (rank 0 asks for work there); the wait goes to `waited`.
constexpr std::chrono::microseconds kSpin{500};

template <class Each>
MPI_Status wait_message(int from, double& waited, Each&& each) {
  const auto start = std::chrono::steady_clock::now();
  MPI_Status status;
  int ready = 0;
  for (;;) {
    MPI_Iprobe(from, MPI_ANY_TAG, MPI_COMM_WORLD, &ready, &status);
    if (ready) break;
    each();
    if (std::chrono::steady_clock::now() - start < kSpin)
      std::this_thread::yield();
    else
      std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  waited += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return status;
}

MPI_Status wait_message(int from, double& waited) {
  return wait_message(from, waited, [] {});
}

// A rank's walk asked by rank 0 to give work away (stealing, ranks other than 0).
class WorkerSplit final : public SubtreeSplit {
 public:
  explicit WorkerSplit(Profile& profile) : profile_(profile) {}
  bool wanted() override {
    if (asked_) {  // give() answered this request
      asked_ = false;
      return false;
    }
    MPI_Status status;
    int ready = 0;
    MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &ready, &status);
    if (!ready) return false;
    receive_words(status);
    if (status.MPI_TAG == kAbandon) throw Abandoned{};
    if (status.MPI_TAG != kSplit)
      throw std::logic_error("mpi convert: a message other than a split request during a walk");
    asked_ = true;
    return true;
  }
  void give(std::optional<SearchJob> job) override {
    if (job) ++profile_.given;
    send_words(job ? job_message(*job, {}) : std::vector<std::uint32_t>{}, 0, kGive);
  }

 private:
  Profile& profile_;
  bool asked_ = false;
};

class RankDriver final : public SubtreeDriver {
 public:
  explicit RankDriver(Ranks ranks) : ranks_(ranks) {}

  std::vector<SubtreePiece> run(SubtreeSearch& search) override {
    Profile profile;
    std::vector<SubtreePiece> pieces;
    const bool steal = static_cast<std::size_t>(ranks_.size) <= kLeadWorks;
    if (ranks_.rank != 0)
      serve(search, steal, profile);
    else if (steal)
      pieces = lead_stealing(search, profile);
    else
      pieces = lead(search, profile);
    profile.write(ranks_.rank);
    return pieces;
  }

 private:
  // Ranks other than 0: explore the jobs rank 0 sends, each piece (or error) sent back;
  // stealing, the walk answers rank 0's requests for work (a request that finds this rank
  // idle is answered with nothing), and a request to abandon it ends it (the piece then
  // comes back as "k-").
  static void serve(SubtreeSearch& search, bool steal, Profile& profile) {
    WorkerSplit split(profile);
    for (;;) {
      const MPI_Status status = wait_message(0, profile.waited);
      const std::vector<std::uint32_t> m = receive_words(status);
      if (status.MPI_TAG == kStop) return;
      if (status.MPI_TAG == kSplit) send_words({}, 0, kGive);  // idle: nothing to give
      if (status.MPI_TAG != kJob) continue;                    // kAbandon when idle
      ++profile.jobs;
      const SubtreeBudget budget{m[0], m[1]};
      const SearchJob job = job_of(m);
      send_text(run_encoded([&] {
                  try {
                    SubtreePiece p = search.explore(job, budget, steal ? &split : nullptr);
                    profile.bases += p.bases;
                    return encode_piece(p);
                  } catch (const Abandoned&) {
                    return std::string("-");
                  }
                }),
                0, kResult);
    }
  }

  // Rank 0, past kLeadWorks ranks: mplrs's scheme (above); it only leads.
  std::vector<SubtreePiece> lead(SubtreeSearch& search, Profile& profile) const {
    const auto size = static_cast<std::size_t>(ranks_.size);
    std::deque<SearchJob> jobs = {SearchJob{search.root(), std::nullopt}};
    std::vector<int> held(size, 0);  // jobs out at each rank
    int out = 0;
    std::vector<SubtreePiece> pieces;
    std::string failure;  // the first error's outcome (run_encoded)
    const auto collect = [&](const MPI_Status& status) {
      const std::string outcome = receive_text(status);
      --held[static_cast<std::size_t>(status.MPI_SOURCE)];
      --out;
      if (outcome[0] != 'k') {
        if (failure.empty()) failure = outcome;
        return;
      }
      if (!failure.empty()) return;
      SubtreePiece p = decode_piece(outcome.substr(1));
      for (SearchBasis& b : p.frontier) jobs.push_back(SearchJob{std::move(b), std::nullopt});
      p.frontier.clear();
      pieces.push_back(std::move(p));
    };
    for (;;) {
      for (int ready = 1; ready;) {  // the pieces back
        MPI_Status status;
        MPI_Iprobe(MPI_ANY_SOURCE, kResult, MPI_COMM_WORLD, &ready, &status);
        if (ready) collect(status);
      }
      if (failure.empty()) {
        const SubtreeBudget budget{jobs.size() > kLong * size ? kBases * kScale : kBases, 0};
        for (std::size_t r = 1; r < size; ++r)
          while (held[r] < kPerRank && !jobs.empty()) {
            send_words(job_message(jobs.front(), budget), static_cast<int>(r), kJob);
            jobs.pop_front();
            ++held[r];
            ++out;
          }
      }
      if (out == 0) break;  // every job is back (after an error: the hand-outs stopped)
      collect(wait_message(MPI_ANY_SOURCE, profile.waited));
    }
    stop_all();
    if (!failure.empty()) rethrow_encoded(failure);
    return pieces;
  }

  // Rank 0, up to kLeadWorks ranks: work stealing (above).
  std::vector<SubtreePiece> lead_stealing(SubtreeSearch& search, Profile& profile) const {
    Stealing s(ranks_.size, profile);
    s.jobs.push_back(SearchJob{search.root(), std::nullopt});
    for (;;) {
      s.serve();
      if (s.failure.empty() && !s.jobs.empty()) {  // a job here, the last given
        const SearchJob job = std::move(s.jobs.back());
        s.jobs.pop_back();
        ++profile.jobs;
        SubtreePiece piece;
        const std::string outcome = run_encoded([&] {
          try {
            piece = search.explore(job, {}, &s);
            return std::string("+");
          } catch (const Abandoned&) {
            return std::string("-");
          }
        });
        if (outcome == "k+") {
          profile.bases += piece.bases;
          s.pieces.push_back(std::move(piece));
        } else if (outcome[0] != 'k') {
          s.fail(outcome);
        }
        continue;
      }
      if (s.settled()) break;  // no job left anywhere (after an error: every walk back)
      const MPI_Status status = wait_message(MPI_ANY_SOURCE, profile.waited, [&] { s.ask(); });
      s.take(status);
    }
    stop_all();
    if (!s.failure.empty()) rethrow_encoded(s.failure);
    return std::move(s.pieces);
  }

  // Rank 0's side of work stealing: the jobs waiting, the other ranks' state, and its own
  // walk's hook (wanted: serve the others; give: its part given away).
  class Stealing final : public SubtreeSplit {
   public:
    Stealing(int size, Profile& profile)
        : busy(static_cast<std::size_t>(size), 0),
          asked(static_cast<std::size_t>(size), 0),
          next_ask(static_cast<std::size_t>(size)),
          profile_(profile) {}

    // The messages waiting, then the jobs to the idle ranks.
    void serve() {
      for (int ready = 1; ready;) {
        MPI_Status status;
        MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &ready, &status);
        if (ready) take(status);
      }
      if (!failure.empty()) return;
      for (std::size_t r = 1; r < busy.size() && !jobs.empty(); ++r)
        if (!busy[r]) {
          send_words(job_message(jobs.front(), {}), static_cast<int>(r), kJob);
          jobs.pop_front();
          busy[r] = 1;
        }
    }

    void take(const MPI_Status& status) {
      const auto r = static_cast<std::size_t>(status.MPI_SOURCE);
      if (status.MPI_TAG == kGive) {
        const std::vector<std::uint32_t> m = receive_words(status);
        asked[r] = 0;
        if (m.empty())
          next_ask[r] = std::chrono::steady_clock::now() + kAskAgain;
        else if (failure.empty())
          jobs.push_back(job_of(m));
        return;
      }
      const std::string outcome = receive_text(status);  // kResult
      busy[r] = 0;
      if (outcome[0] != 'k') {
        fail(outcome);
      } else if (outcome != "k-" && failure.empty()) {
        SubtreePiece p = decode_piece(outcome.substr(1));
        for (SearchBasis& b : p.frontier) jobs.push_back(SearchJob{std::move(b), std::nullopt});
        p.frontier.clear();
        pieces.push_back(std::move(p));
      }
    }

    void fail(const std::string& outcome) {
      if (!failure.empty()) return;
      failure = outcome;
      jobs.clear();
      for (std::size_t r = 1; r < busy.size(); ++r)
        if (busy[r]) send_words({}, static_cast<int>(r), kAbandon);
    }

    // An idle rank (rank 0 included when `self`) and no job waiting.
    bool starving(bool self) const {
      if (!failure.empty() || !jobs.empty()) return false;
      if (self) return true;
      for (std::size_t r = 1; r < busy.size(); ++r)
        if (!busy[r]) return true;
      return false;
    }

    // Rank 0 idle: each busy rank not asked yet is asked for work (not again soon after it
    // had none).
    void ask() {
      if (!starving(true)) return;
      const auto now = std::chrono::steady_clock::now();
      for (std::size_t r = 1; r < busy.size(); ++r)
        if (busy[r] && !asked[r] && now >= next_ask[r]) {
          send_words({}, static_cast<int>(r), kSplit);
          asked[r] = 1;
        }
    }

    // No job waiting or out, no request unanswered.
    bool settled() const {
      if (!jobs.empty() && failure.empty()) return false;
      for (std::size_t r = 1; r < busy.size(); ++r)
        if (busy[r] || asked[r]) return false;
      return true;
    }

    bool wanted() override {
      if (given_) {  // give() answered at this poll
        given_ = false;
        return false;
      }
      serve();
      if (!failure.empty()) throw Abandoned{};
      given_ = starving(false);
      return given_;
    }

    void give(std::optional<SearchJob> job) override {
      if (!job) {  // nothing here: ask the others
        for (std::size_t r = 1; r < busy.size(); ++r)
          if (busy[r] && !asked[r] && std::chrono::steady_clock::now() >= next_ask[r]) {
            send_words({}, static_cast<int>(r), kSplit);
            asked[r] = 1;
          }
        return;
      }
      ++profile_.given;
      jobs.push_back(std::move(*job));
      serve();
    }

    std::deque<SearchJob> jobs;
    std::vector<char> busy, asked;  // per rank: a job out; a request for work unanswered
    std::vector<std::chrono::steady_clock::time_point> next_ask;
    std::vector<SubtreePiece> pieces;
    std::string failure;  // the first error's outcome (run_encoded)

   private:
    Profile& profile_;
    bool given_ = false;
  };

  void stop_all() const {
    for (int r = 1; r < ranks_.size; ++r) send_words({}, r, kStop);
  }

  Ranks ranks_;
};

}  // namespace

std::unique_ptr<SubtreeDriver> rank_subtree_driver() {
  const Ranks r = mpi_ranks();
  if (r.size == 1) return nullptr;
  return std::make_unique<RankDriver>(r);
}

#else

std::unique_ptr<SubtreeDriver> rank_subtree_driver() { return nullptr; }

#endif

}  // namespace polycone::cli
