#include "io/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

namespace lightlab {
namespace {

namespace fs = std::filesystem;

// A fresh, empty folder per test, removed afterwards.
class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    m_folder =
        fs::temp_directory_path() / ("lightlab-atomic-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
    fs::remove_all(m_folder);
    fs::create_directories(m_folder);
  }
  void TearDown() override { fs::remove_all(m_folder); }

  const fs::path& folder() const { return m_folder; }

  std::set<std::string> entries() const {
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(m_folder)) {
      names.insert(e.path().filename().string());
    }
    return names;
  }

 private:
  fs::path m_folder;
};

std::string readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST_F(AtomicFile, WritesTheWholeContentAndNothingElse) {
  const fs::path file = folder() / "scene.json";
  const std::string text = std::string("{\"version\": 1}\n") + std::string(100000, 'x') + '\0' + "end";
  ASSERT_EQ(writeTextAtomically(file, text), std::nullopt);
  EXPECT_EQ(readAll(file), text);
  EXPECT_EQ(entries(), std::set<std::string>{"scene.json"}) << "a temporary was left behind";
}

TEST_F(AtomicFile, NewFileIsAsReadableAsAnyNewFile) {
  const fs::path file = folder() / "shot.png";
  ASSERT_EQ(writeTextAtomically(file, "png"), std::nullopt);
  const mode_t mask = umask(022);
  umask(mask);
  struct stat st {};
  ASSERT_EQ(stat(file.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask);
}

TEST_F(AtomicFile, ReplacesAnExistingFile) {
  const fs::path file = folder() / "viewer.json";
  std::ofstream(file) << "old";
  ASSERT_EQ(writeTextAtomically(file, "new"), std::nullopt);
  EXPECT_EQ(readAll(file), "new");
  EXPECT_EQ(entries(), std::set<std::string>{"viewer.json"});
}

TEST_F(AtomicFile, FailedWriteLeavesTheExistingFileAndNoTemporary) {
  const fs::path file = folder() / "shot.png";
  std::ofstream(file) << "the picture before";
  const auto problem = writeFileAtomically(file, [](std::FILE* out) -> std::optional<std::string> {
    std::fputs("half a pict", out);
    return "PNG encoding failed: out of memory";
  });
  ASSERT_TRUE(problem);
  EXPECT_EQ(*problem, file.string() + ": cannot write: PNG encoding failed: out of memory");
  EXPECT_EQ(readAll(file), "the picture before");
  EXPECT_EQ(entries(), std::set<std::string>{"shot.png"}) << "the temporary was not removed";
}

TEST_F(AtomicFile, MissingFolderIsAnErrorAndCreatesNothing) {
  const fs::path file = folder() / "no-such-folder" / "scene.json";
  const auto problem = writeTextAtomically(file, "{}");
  ASSERT_TRUE(problem);
  EXPECT_NE(problem->find("does not exist"), std::string::npos) << *problem;
  EXPECT_NE(problem->find(file.string()), std::string::npos) << *problem;
  EXPECT_TRUE(entries().empty());
}

TEST_F(AtomicFile, UnwritableFolderIsAnErrorAndLeavesNoTemporary) {
  // /proc/self accepts no new files, even from root (chmod would not stop root).
  const fs::path file = "/proc/self/lightlab-atomic-test.json";
  const auto problem = writeTextAtomically(file, "{}");
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->rfind(file.string() + ": cannot write", 0), 0u) << *problem;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc/self", ec)) {
    EXPECT_EQ(e.path().filename().string().find("lightlab-atomic-test"), std::string::npos) << e.path();
  }
}

TEST_F(AtomicFile, FolderInThePlaceOfTheFileIsAnError) {
  const fs::path file = folder() / "out.png";
  fs::create_directories(file);
  const auto problem = writeTextAtomically(file, "png");
  ASSERT_TRUE(problem);
  EXPECT_NE(problem->find("is a folder"), std::string::npos) << *problem;
  EXPECT_EQ(entries(), std::set<std::string>{"out.png"});
  EXPECT_TRUE(fs::is_directory(file));
}

}  // namespace
}  // namespace lightlab
