// libcablenet_study_mpi: the study's cases spread over the ranks of mpirun (docs/studies.md,
// "Across machines"). Rank 0 hands out the cases one at a time on request, so a rank with short
// cases takes more of them; the other ranks send it each finished row, and it writes results.csv
// as a single process does. Only this library links libmpi: `cablenet run` never loads it.
#include <fcntl.h>
#include <mpi.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include "study/case_distributor.hpp"

namespace cablenet {

namespace {

enum Tag : int {
  kRequest = 1,  ///< a rank asks rank 0 for a case (no data)
  kCase,         ///< rank 0's answer: the entry of the list of cases to run (count: none left)
  kRow,          ///< a finished row, as JSON text
  kDone,         ///< a rank has sent its last row
};

/// An idle rank waits in steps of this instead of spinning on a core its cases could use.
constexpr std::chrono::microseconds kIdlePoll{500};

class MpiCaseDistributor final : public CaseDistributor {
 public:
  MpiCaseDistributor() {
    int provided = 0;
    // Serialized: a rank's threads call MPI one at a time (mutex_), rank 0's server alone.
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    if (provided < MPI_THREAD_SERIALIZED) {
      MPI_Finalize();
      throw std::runtime_error("this MPI library does not let threads call it (MPI_THREAD_SERIALIZED)");
    }
    // Every rank sees the same study file and the same mistakes in it: only rank 0 says so.
    // The others keep their stderr for an error of their own (abort_if_running).
    stderr_ = ::fcntl(STDERR_FILENO, F_DUPFD_CLOEXEC, 0);
    if (rank_ != 0) silence_stderr();
  }

  ~MpiCaseDistributor() override {
    if (running()) MPI_Abort(MPI_COMM_WORLD, 1);  // unwinding past end(): the others would wait
    if (!agreed_) agree(false);  // an error before begin(): the others are in (or will reach) its vote
    // MPI_Finalize waits for every rank busily; a rank done early waits here idle instead.
    MPI_Request barrier;
    MPI_Ibarrier(MPI_COMM_WORLD, &barrier);
    for (int flag = 0; MPI_Test(&barrier, &flag, MPI_STATUS_IGNORE), !flag;)
      std::this_thread::sleep_for(kIdlePoll);
    MPI_Finalize();
    // A rank other than 0 stays silent: main() prints the error this unwinds from after us.
    if (stderr_ >= 0) ::close(stderr_);
  }

  bool leader() const override { return rank_ == 0; }

  std::string worker(unsigned thread) const override {
    return std::to_string(rank_) + ":" + std::to_string(thread);
  }

  void begin(bool ready, std::size_t count, std::function<void(CaseRow)> arrived) override {
    const int first_not_ready = agree(ready);
    if (first_not_ready < size_) {
      if (!ready) return;  // this rank's own error says why
      throw std::runtime_error("the study did not start: rank " + std::to_string(first_not_ready) +
                               " could not (every rank must read the study and its base, and rank 0 "
                               "take the study's folder; only rank 0 prints its errors)");
    }
    count_ = count;
    arrived_ = std::move(arrived);
    begun_ = true;
    if (leader()) server_ = std::thread([this] { serve(); });
  }

  std::size_t next() override {
    if (leader()) return std::min<std::size_t>(next_++, count_);
    const std::lock_guard<std::mutex> guard(mutex_);
    if (exhausted_) return count_;
    unsigned long long entry = 0;
    MPI_Send(nullptr, 0, MPI_BYTE, 0, kRequest, MPI_COMM_WORLD);
    MPI_Recv(&entry, 1, MPI_UNSIGNED_LONG_LONG, 0, kCase, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    exhausted_ = entry >= count_;
    return static_cast<std::size_t>(std::min<unsigned long long>(entry, count_));
  }

  void finished(const CaseRow& row) override {
    if (leader()) return;
    const std::string text = row_to_json(row).dump();
    const std::lock_guard<std::mutex> guard(mutex_);
    MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, kRow, MPI_COMM_WORLD);
  }

  void end() override {
    if (!begun_ || ended_) return;
    if (leader()) {
      server_.join();
    } else {
      const std::lock_guard<std::mutex> guard(mutex_);
      MPI_Send(nullptr, 0, MPI_BYTE, 0, kDone, MPI_COMM_WORLD);
    }
    ended_ = true;
  }

  void abort_if_running(const std::string& message) override {
    if (!running()) return;
    say("cablenet study: rank " + std::to_string(rank_) + " of " + std::to_string(size_) + ": " + message +
        "\ncablenet study: ending every rank");
    MPI_Abort(MPI_COMM_WORLD, 1);
  }

 private:
  bool running() const { return begun_ && !ended_; }

  /// begin()'s vote, which every rank casts once: the lowest rank not ready, size_ when all are.
  int agree(bool ready) {
    agreed_ = true;
    int first = ready ? size_ : rank_;
    MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    return first;
  }

  void say(const std::string& line) const {
    const std::string text = line + "\n";
    if (::write(stderr_ >= 0 ? stderr_ : STDERR_FILENO, text.data(), text.size()) < 0) {
      // Nothing left to tell it to.
    }
  }

  /// Rank 0's answers to the others until each has sent its last row.
  void serve() {
    try {
      for (int ranks_left = size_ - 1; ranks_left > 0;) {
        int pending = 0;
        MPI_Status status;
        MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &pending, &status);
        if (!pending) {
          std::this_thread::sleep_for(kIdlePoll);
          continue;
        }
        if (status.MPI_TAG == kRow) {
          int length = 0;
          MPI_Get_count(&status, MPI_CHAR, &length);
          std::string text(static_cast<std::size_t>(length), '\0');
          MPI_Recv(text.data(), length, MPI_CHAR, status.MPI_SOURCE, kRow, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
          arrived_(row_from_json(Json::parse(text)));
          continue;
        }
        MPI_Recv(nullptr, 0, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (status.MPI_TAG == kDone) {
          --ranks_left;
        } else {
          const unsigned long long entry = std::min<std::size_t>(next_++, count_);
          MPI_Send(&entry, 1, MPI_UNSIGNED_LONG_LONG, status.MPI_SOURCE, kCase, MPI_COMM_WORLD);
        }
      }
    } catch (const std::exception& e) {
      say(std::string("cablenet study: rank 0: gathering the rows failed: ") + e.what());
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
  }

  int rank_ = 0, size_ = 1;
  int stderr_ = -1;  ///< the stderr the rank was started with
  std::size_t count_ = 0;
  std::function<void(CaseRow)> arrived_;
  std::atomic<std::size_t> next_{0};  ///< rank 0: the next entry to hand out, to itself or another
  std::mutex mutex_;                  ///< another rank: one MPI call at a time
  bool exhausted_ = false;            ///< another rank: rank 0 said none is left
  bool agreed_ = false, begun_ = false, ended_ = false;
  std::thread server_;  ///< rank 0's answers to the others
};

}  // namespace

}  // namespace cablenet

/// The library's one entry point (study/case_distributor.hpp, load_case_distributor).
extern "C" __attribute__((visibility("default"))) cablenet::CaseDistributor*
cablenet_study_mpi_distributor() {
  return new cablenet::MpiCaseDistributor();
}
