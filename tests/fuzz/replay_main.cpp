// A stand-in for libFuzzer's main, so that every fuzz target also runs in the gcc builds (the
// release and asan presets CI builds, which have no libFuzzer): the target's
// LLVMFuzzerTestOneInput over every seed and saved reproducer, then a fixed number of simple
// mutations of them (byte flips, random bytes, inserts, deletes, duplicated ranges, splices of
// two inputs). The mutations come from a fixed PRNG seed, so a run is the same sequence every
// time; a time cap only cuts it short (on a slow sanitizer build), and the count actually run
// is printed. It finds far less than libFuzzer (no coverage feedback), but it runs each
// target's invariants under ASan and UBSan in every CI run.
//
//   fuzz_X_replay [--mutations N] [--max-seconds S] [--seed K] [--max-len L] PATH...
//
// PATH is a file or a folder of files (not recursive). A crash, a sanitizer report or a
// target's __builtin_trap ends the process; the input being run is first written to
// fuzz-replay-crash (in the working directory) and named on stderr, so that it can be kept in
// tests/fuzz/regressions/<target>/.

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#define NESY_REPLAY_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define NESY_REPLAY_ASAN 1
#endif
#endif
#ifdef NESY_REPLAY_ASAN
#include <sanitizer/common_interface_defs.h>
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
// Optional in a target, as in libFuzzer.
extern "C" __attribute__((weak)) int LLVMFuzzerInitialize(int* argc, char*** argv);

namespace {

using Input = std::vector<std::uint8_t>;

// The input being run, for the signal handler (which may only use async-signal-safe calls).
const Input* g_current = nullptr;

void save_current_input() {
  if (g_current != nullptr) {
    const int fd = ::open("fuzz-replay-crash", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      const std::uint8_t* p = g_current->data();
      std::size_t left = g_current->size();
      while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n <= 0) break;
        p += n;
        left -= static_cast<std::size_t>(n);
      }
      ::close(fd);
    }
    static const char kNote[] = "fuzz replay: the failing input is in ./fuzz-replay-crash\n";
    (void)!::write(STDERR_FILENO, kNote, sizeof kNote - 1);
    g_current = nullptr;  // once: a sanitizer's death callback may follow the signal
  }
}

void on_fatal_signal(int signal_number) {
  save_current_input();
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

// splitmix64: small, fast and the same on every platform.
struct Random {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }
};

// Bytes that matter to the readers (JSON and PDDL punctuation, fences, digits, an RTDE
// type byte), so that random bytes are not almost all noise.
constexpr char kInteresting[] = "{}[]\":,()`~-0123456789.eE\n \\;?UMOIVvSP\xFF\x80";

void mutate(Input& in, const std::vector<Input>& corpus, Random& rng, std::size_t max_len) {
  const std::size_t steps = 1 + rng.below(4);
  for (std::size_t s = 0; s < steps; ++s) {
    switch (rng.below(7)) {
      case 0:  // flip a bit
        if (!in.empty()) in[rng.below(in.size())] ^= static_cast<std::uint8_t>(1u << rng.below(8));
        break;
      case 1:  // a random byte, or an interesting one
        if (!in.empty())
          in[rng.below(in.size())] = rng.below(2) != 0
                                         ? static_cast<std::uint8_t>(rng.next())
                                         : static_cast<std::uint8_t>(kInteresting[rng.below(sizeof kInteresting - 1)]);
        break;
      case 2:  // insert a byte
        in.insert(in.begin() + static_cast<std::ptrdiff_t>(rng.below(in.size() + 1)),
                  static_cast<std::uint8_t>(kInteresting[rng.below(sizeof kInteresting - 1)]));
        break;
      case 3: {  // delete a range
        if (in.empty()) break;
        const std::size_t at = rng.below(in.size());
        const std::size_t n = 1 + rng.below(std::min<std::size_t>(in.size() - at, 16));
        in.erase(in.begin() + static_cast<std::ptrdiff_t>(at), in.begin() + static_cast<std::ptrdiff_t>(at + n));
        break;
      }
      case 4: {  // duplicate a range
        if (in.empty()) break;
        const std::size_t at = rng.below(in.size());
        const std::size_t n = 1 + rng.below(std::min<std::size_t>(in.size() - at, 32));
        const Input piece(in.begin() + static_cast<std::ptrdiff_t>(at),
                          in.begin() + static_cast<std::ptrdiff_t>(at + n));
        in.insert(in.begin() + static_cast<std::ptrdiff_t>(rng.below(in.size() + 1)), piece.begin(), piece.end());
        break;
      }
      case 5: {  // splice: the head of this input, the tail of another
        const Input& other = corpus[rng.below(corpus.size())];
        const std::size_t cut = rng.below(in.size() + 1);
        const std::size_t from = rng.below(other.size() + 1);
        in.resize(cut);
        in.insert(in.end(), other.begin() + static_cast<std::ptrdiff_t>(from), other.end());
        break;
      }
      default:  // truncate
        in.resize(rng.below(in.size() + 1));
        break;
    }
  }
  if (in.size() > max_len) in.resize(max_len);
}

bool read_file(const std::filesystem::path& path, Input& out) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  out.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  return true;
}

int usage() {
  std::fprintf(stderr, "usage: fuzz_X_replay [--mutations N] [--max-seconds S] [--seed K] [--max-len L] PATH...\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t mutations = 0;
  double max_seconds = 1e9;
  std::uint64_t seed = 1;
  std::size_t max_len = 65536;
  std::vector<std::filesystem::path> paths;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    const char* v = nullptr;
    if (a == "--mutations" && (v = value())) {
      mutations = std::strtoull(v, nullptr, 10);
    } else if (a == "--max-seconds" && (v = value())) {
      max_seconds = std::strtod(v, nullptr);
    } else if (a == "--seed" && (v = value())) {
      seed = std::strtoull(v, nullptr, 10);
    } else if (a == "--max-len" && (v = value())) {
      max_len = std::strtoull(v, nullptr, 10);
    } else if (a.starts_with("--")) {
      return usage();
    } else {
      paths.emplace_back(a);
    }
  }

  std::vector<std::filesystem::path> files;
  for (const auto& p : paths) {
    std::error_code ec;
    if (std::filesystem::is_directory(p, ec)) {
      for (const auto& entry : std::filesystem::directory_iterator(p))
        if (entry.is_regular_file()) files.push_back(entry.path());
    } else if (std::filesystem::is_regular_file(p, ec)) {
      files.push_back(p);
    } else {
      std::fprintf(stderr, "fuzz replay: no such file or folder: %s\n", p.c_str());
      return 2;
    }
  }
  std::sort(files.begin(), files.end());  // directory order differs between file systems
  if (files.empty()) {
    std::fprintf(stderr, "fuzz replay: no inputs\n");
    return 2;
  }

  // A trap (a target's broken invariant) or an abort; under ASan, its own SEGV handler
  // reports and then dies through the death callback, so SEGV is left to it.
  for (int s : {SIGILL, SIGABRT, SIGTRAP}) std::signal(s, on_fatal_signal);
#ifdef NESY_REPLAY_ASAN
  __sanitizer_set_death_callback(save_current_input);
#else
  for (int s : {SIGSEGV, SIGBUS, SIGFPE}) std::signal(s, on_fatal_signal);
#endif
  if (LLVMFuzzerInitialize != nullptr) LLVMFuzzerInitialize(&argc, &argv);

  std::vector<Input> corpus;
  corpus.reserve(files.size());
  for (const auto& f : files) {
    Input in;
    if (!read_file(f, in)) {
      std::fprintf(stderr, "fuzz replay: cannot read %s\n", f.c_str());
      return 2;
    }
    std::fprintf(stderr, "%s\n", f.c_str());  // before running: the last line names a crashing file
    g_current = &in;
    LLVMFuzzerTestOneInput(in.data(), in.size());
    g_current = nullptr;
    corpus.push_back(std::move(in));
  }

  const auto start = std::chrono::steady_clock::now();
  Random rng{seed};
  std::size_t done = 0;
  for (; done < mutations; ++done) {
    if ((done & 63) == 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > max_seconds)
      break;
    Input in = corpus[rng.below(corpus.size())];
    mutate(in, corpus, rng, max_len);
    g_current = &in;
    LLVMFuzzerTestOneInput(in.data(), in.size());
    g_current = nullptr;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("fuzz replay: %zu inputs, %zu of %zu mutations (seed %llu) in %.1f s%s\n", corpus.size(), done, mutations,
              static_cast<unsigned long long>(seed), seconds, done < mutations ? ", cut short by --max-seconds" : "");
  return 0;
}
