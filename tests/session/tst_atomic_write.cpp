// Saving replaces a file's content, and nothing else: a symbolic link is written through, a
// device, folder or pipe at the path is refused, and the file keeps its permissions (a new
// one follows the umask). Issue "Hostile and huge inputs", item 6.

#include <sys/stat.h>
#include <unistd.h>

#include <QTemporaryDir>
#include <QtTest>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "platform/atomic_write.h"

using nesy::platform::write_file_atomically;

namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

mode_t mode_of(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return 0;
  return st.st_mode;
}

bool only_these_in(const QTemporaryDir& dir, std::size_t count) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path().toStdString())) ++n;
  return n == count;  // no temporary file left behind
}

}  // namespace

class TestAtomicWrite : public QObject {
  Q_OBJECT

 private slots:
  void aSymlinkIsWrittenThrough() {
    QTemporaryDir dir;
    const std::string target = dir.filePath("real.nesy").toStdString();
    const std::string link = dir.filePath("link.nesy").toStdString();
    std::ofstream(target) << "old";
    QCOMPARE(::symlink("real.nesy", link.c_str()), 0);  // relative, as people make them
    QCOMPARE(write_file_atomically(link, "new"), std::string());
    QVERIFY(S_ISLNK(mode_of(link)));  // still a link
    QCOMPARE(read_all(target), std::string("new"));
    QVERIFY(only_these_in(dir, 2));

    // A link to a file not made yet: the file it names is made; the link stays.
    const std::string dangling = dir.filePath("later.nesy").toStdString();
    QCOMPARE(::symlink("made-by-save.nesy", dangling.c_str()), 0);
    QCOMPARE(write_file_atomically(dangling, "first"), std::string());
    QVERIFY(S_ISLNK(mode_of(dangling)));
    QCOMPARE(read_all(dir.filePath("made-by-save.nesy").toStdString()), std::string("first"));
  }

  void onlyARegularFileIsReplaced() {
    QTemporaryDir dir;
    const std::string fifo = dir.filePath("pipe").toStdString();
    QCOMPARE(::mkfifo(fifo.c_str(), 0600), 0);
    const std::string refused = write_file_atomically(fifo, "x");
    QCOMPARE(refused, fifo + ": is a pipe, not replaced");
    QVERIFY(S_ISFIFO(mode_of(fifo)));
    const std::string folder = dir.filePath("folder").toStdString();
    QVERIFY(std::filesystem::create_directory(folder));
    QCOMPARE(write_file_atomically(folder, "x"), folder + ": is a folder, not replaced");
    QVERIFY(S_ISDIR(mode_of(folder)));
    // Through a link to a pipe: refused too, naming the path the caller gave.
    const std::string link = dir.filePath("to-pipe").toStdString();
    QCOMPARE(::symlink("pipe", link.c_str()), 0);
    QCOMPARE(write_file_atomically(link, "x"), link + ": is a pipe, not replaced");
    QVERIFY(only_these_in(dir, 3));
  }

  void theFileKeepsItsModeAndANewOneFollowsTheUmask() {
    QTemporaryDir dir;
    const std::string secret = dir.filePath("private.nesy").toStdString();
    std::ofstream(secret) << "old";
    QCOMPARE(::chmod(secret.c_str(), 0600), 0);
    QCOMPARE(write_file_atomically(secret, "new"), std::string());
    QCOMPARE(mode_of(secret) & 07777, mode_t{0600});

    const mode_t before = ::umask(077);  // this suite runs on one thread
    const std::string fresh = dir.filePath("fresh.nesy").toStdString();
    const std::string error = write_file_atomically(fresh, "x");
    ::umask(022);
    const std::string fresh022 = dir.filePath("fresh022.nesy").toStdString();
    const std::string error022 = write_file_atomically(fresh022, "x");
    ::umask(before);
    QCOMPARE(error, std::string());
    QCOMPARE(mode_of(fresh) & 07777, mode_t{0600});
    QCOMPARE(error022, std::string());
    QCOMPARE(mode_of(fresh022) & 07777, mode_t{0644});
  }

  void aLinkLoopIsAnError() {
    QTemporaryDir dir;
    const std::string a = dir.filePath("a").toStdString();
    const std::string b = dir.filePath("b").toStdString();
    QCOMPARE(::symlink("b", a.c_str()), 0);
    QCOMPARE(::symlink("a", b.c_str()), 0);
    QCOMPARE(write_file_atomically(a, "x"), a + ": too many levels of symbolic links");
  }
};

QTEST_GUILESS_MAIN(TestAtomicWrite)
#include "tst_atomic_write.moc"
