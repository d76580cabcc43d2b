// The harness of the bad-input cases (bad_input_cases.h): the shared inputs, the run under a
// time limit and a file-size limit, the checks, and the check that docs/robustness.md's table
// lists exactly these cases with what each says.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <set>
#include <sstream>

#include "calibration/correspondence_file.h"
#include "calibration/synthetic_samples.h"
#include "tests/app/bad_input_cases.h"
#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"
#include "vision/camera/camera.h"
#include "vision/camera/camera_file.h"
#include "vision/geometry/robot_config.h"

namespace sv::test {
namespace {

namespace fs = std::filesystem;

constexpr int kTimeLimitS = 60;  // a hang is a failure, not a stuck suite

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void Replace(std::string& s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
}

// `text` with its first `from` replaced by `to` (the damage must apply).
std::string Damaged(const std::string& text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not found to damage";
  if (at == std::string::npos) return text;
  return text.substr(0, at) + to + text.substr(at + from.size());
}

void CopyFolder(const fs::path& from, const fs::path& to) { fs::copy(from, to, fs::copy_options::recursive); }

void Truncate(const fs::path& file, double keep) {
  const std::string bytes = Slurp(file);
  WriteText(file, bytes.substr(0, static_cast<size_t>(static_cast<double>(bytes.size()) * keep)));
}

// The shared inputs ({d}); see BadInputFixture().
void MakeFixture(const fs::path& d) {
  auto run = [](const std::vector<std::string>& args) {
    const CliRun r = RunCli(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  };
  run({"synth", "--out", (d / "rec").string(), "--frames", "3", "--seed", "7"});
  run({"detect", (d / "rec").string(), "--out", (d / "detections.jsonl").string(), "--quiet"});
  run({"samples", "harvest", (d / "rec").string(), "--out", (d / "set").string(), "--quiet"});
  const std::string frame1 = "frames/000001.png";
  CopyFolder(d / "rec", d / "rec_truncated");
  Truncate(d / "rec_truncated" / frame1, 0.3);
  CopyFolder(d / "rec", d / "rec_wrong_size");
  const cv::Mat frame = cv::imread((d / "rec" / frame1).string());
  cv::Mat small;
  cv::resize(frame, small, cv::Size(160, 120));
  cv::imwrite((d / "rec_wrong_size" / frame1).string(), small);
  CopyFolder(d / "rec", d / "rec_inf_metadata");
  WriteText(d / "rec_inf_metadata/metadata.jsonl",
            Damaged(Slurp(d / "rec/metadata.jsonl"), "\"stamp_s\":0", "\"stamp_s\":1e999"));
  CopyFolder(d / "rec", d / "rec_empty_metadata");
  WriteText(d / "rec_empty_metadata/metadata.jsonl", "");
  CopyFolder(d / "rec", d / "rec_empty_truth");
  WriteText(d / "rec_empty_truth/ground_truth.jsonl", "");
  CopyFolder(d / "rec", d / "rec_inf_truth");
  WriteText(d / "rec_inf_truth/ground_truth.jsonl",
            Damaged(Slurp(d / "rec/ground_truth.jsonl"), "\"area_fraction\":", "\"area_fraction\":1e999,\"x\":"));
  fs::create_directories(d / "images_truncated");
  fs::copy(d / "rec" / frame1, d / "images_truncated/a.png");
  Truncate(d / "images_truncated/a.png", 0.3);
  fs::create_directories(d / "images_truncated_jpeg");
  cv::imwrite((d / "images_truncated_jpeg/a.jpg").string(), frame);
  Truncate(d / "images_truncated_jpeg/a.jpg", 0.5);
  {
    cv::VideoWriter w((d / "clip_truncated.avi").string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0,
                      frame.size());
    ASSERT_TRUE(w.isOpened()) << "no MJPG writer in this OpenCV build";
    for (int i = 0; i < 10; ++i) w.write(frame);
  }
  Truncate(d / "clip_truncated.avi", 0.4);
  WriteText(d / "empty", "");
  fs::create_directories(d / "folder");
  WriteText(d / "afile", "a file, not a folder\n");
  const std::string camera = Slurp(d / "rec/camera.yaml");
  WriteText(d / "camera_nan.yaml", Damaged(camera, "data: [ 316.80000000000001", "data: [ .nan"));
  WriteText(d / "camera_inf.yaml", Damaged(camera, "data: [ 316.80000000000001", "data: [ .inf"));
  WriteText(d / "config_nan.yaml", "%YAML:1.0\n---\nrelative_white:\n   factor: .nan\n");
  WriteText(d / "config_inf.yaml", "%YAML:1.0\n---\ngreen:\n   s_min: .inf\n");
  WriteText(d / "robot_nan.yaml",
            Damaged(Slurp(d / "rec/robot.yaml"), "torso_height_m: 0.45", "torso_height_m: .nan #"));
  const std::string detections = Slurp(d / "detections.jsonl");
  WriteText(d / "detections_inf.jsonl", Damaged(detections, "\"stamp_s\":0", "\"stamp_s\":-1e999"));
  // Cut inside the second line, after its first key: {"frame":1,"stamp_s":
  WriteText(d / "detections_truncated.jsonl", detections.substr(0, detections.find('\n') + 1 + 21));
  // A correspondence file of 20 clicks (calibrate-kinematics), and damaged copies.
  ASSERT_TRUE(vision::WriteCameraFile(d / "camera.yaml", vision::DefaultWideAngleCamera()).ok());
  ASSERT_TRUE(vision::WriteRobotConfig(d / "robot.yaml", vision::RobotConfig{}).ok());
  calibration::CorrespondenceSet set;
  set.camera = "camera.yaml";
  set.robot = fs::path("robot.yaml");
  calibration::SyntheticSampleOptions so;
  set.samples = calibration::MakeSyntheticSamples(vision::DefaultWideAngleCamera(), vision::RobotDescription{}, so);
  ASSERT_TRUE(calibration::WriteCorrespondenceFile(d / "samples.json", set).ok());
  const std::string samples = Slurp(d / "samples.json");
  WriteText(d / "samples_inf.json", Damaged(samples, "\"pixel\":", "\"pixel\":1e999,\"unused\":"));
  WriteText(d / "samples_camera_nan.json", Damaged(samples, "\"camera.yaml\"", "\"camera_nan.yaml\""));
  WriteText(d / "samples_robot_nan.json", Damaged(samples, "\"robot.yaml\"", "\"robot_nan.yaml\""));
  // Sample sets: one with an infinite box, one whose first crop is cut short.
  CopyFolder(d / "set", d / "set_inf");
  WriteText(d / "set_inf/index.json", Damaged(Slurp(d / "set/index.json"), "\"box\":[", "\"box\":[1e999,"));
  CopyFolder(d / "set", d / "set_truncated_crop");
  Truncate(d / "set_truncated_crop/crops/000000.png", 0.5);
  // An MSL-style folder (image and YOLO labels beside) with a truncated JPEG.
  fs::create_directories(d / "msl_truncated");
  fs::copy(d / "images_truncated_jpeg/a.jpg", d / "msl_truncated/a.jpg");
  WriteText(d / "msl_truncated/a.txt", "");
}

struct Fixture {
  ScratchDir dir;
  Fixture() { MakeFixture(dir.path()); }
};

std::string Expand(std::string s, const fs::path& t) {
  Replace(s, "{d}", BadInputFixture().string());
  Replace(s, "{t}", t.string());
  return s;
}

struct Outcome {
  int exit_code = -1;
  int signal = 0;
  bool timed_out = false;
  std::string out, err;
};

// Runs the CLI with `args`: stdin /dev/null, stdout and stderr through pipes (not files, so the
// file-size limit does not touch them), killed after kTimeLimitS.
Outcome RunBounded(const std::vector<std::string>& args, long file_size_limit) {
  int out_pipe[2], err_pipe[2];
  EXPECT_EQ(::pipe(out_pipe), 0);
  EXPECT_EQ(::pipe(err_pipe), 0);
  // SV_BAD_INPUT_CLI runs the cases against another build of the CLI (the inputs are still made
  // by this one), e.g. to count what an older one gets wrong.
  const char* other = std::getenv("SV_BAD_INPUT_CLI");
  std::vector<std::string> argv_s = {other && *other ? other : SV_CLI_PATH};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_RDONLY);
    ::dup2(null, 0);
    ::dup2(out_pipe[1], 1);
    ::dup2(err_pipe[1], 2);
    ::close(out_pipe[0]);
    ::close(err_pipe[0]);
    if (file_size_limit > 0) {
      const rlimit limit{static_cast<rlim_t>(file_size_limit), static_cast<rlim_t>(file_size_limit)};
      ::setrlimit(RLIMIT_FSIZE, &limit);
      ::signal(SIGXFSZ, SIG_IGN);  // a write past the limit fails with EFBIG, as on a full disk
    }
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(out_pipe[1]);
  ::close(err_pipe[1]);
  Outcome o;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(kTimeLimitS);
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  std::string* sinks[2] = {&o.out, &o.err};
  int open_pipes = 2;
  while (open_pipes > 0) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) {
      o.timed_out = true;
      ::kill(pid, SIGKILL);
      break;
    }
    if (::poll(fds, 2, static_cast<int>(left)) < 0) continue;
    for (int k = 0; k < 2; ++k) {
      if (fds[k].fd < 0 || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char buf[4096];
      const ssize_t n = ::read(fds[k].fd, buf, sizeof buf);
      if (n > 0) {
        sinks[k]->append(buf, static_cast<size_t>(n));
      } else {
        ::close(fds[k].fd);
        fds[k].fd = -1;
        --open_pipes;
      }
    }
  }
  for (const pollfd& f : fds)
    if (f.fd >= 0) ::close(f.fd);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (WIFEXITED(status)) o.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) o.signal = WTERMSIG(status);
  return o;
}

// Every file and folder under `root` with its bytes ("/" for a folder).
std::map<std::string, std::string> Snapshot(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const std::string name = fs::relative(e.path(), root).string();
    files[name] = e.is_directory() ? "/" : Slurp(e.path());
  }
  return files;
}

// What a terminal shows of stderr: a progress line erased with "\r\x1b[K" does not count.
std::string Shown(const std::string& err) {
  const size_t at = err.rfind("\r\x1b[K");
  return at == std::string::npos ? err : err.substr(at + 4);
}

}  // namespace

const fs::path& BadInputFixture() {
  static const Fixture fixture;  // made on first use, removed at the end of the process
  return fixture.dir.path();
}

void ExpectBadInputHandled(const BadInputCase& c) {
  SCOPED_TRACE("case " + c.id);
  ScratchDir t;
  for (const auto& [name, content] : c.before) {
    if (!name.empty() && name.back() == '/') {
      fs::create_directories(t / name);
    } else if (!content.empty() && content[0] == '@') {
      fs::copy(Expand(content.substr(1), t.path()), t / name, fs::copy_options::recursive);
    } else {
      fs::create_directories((t / name).parent_path());
      WriteText(t / name, Expand(content, t.path()));
    }
  }
  const auto before = Snapshot(t.path());
  std::vector<std::string> args;
  for (const std::string& a : c.args) args.push_back(Expand(a, t.path()));
  const Outcome o = RunBounded(args, c.file_size_limit);
  std::string line = Shown(o.err);
  EXPECT_FALSE(o.timed_out) << "ran past " << kTimeLimitS << " s";
  EXPECT_EQ(o.signal, 0) << "killed by signal " << o.signal;
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << "stderr: " << o.err;
  EXPECT_EQ(line.rfind("soccer-vision-cli: ", 0), 0u) << line;
  EXPECT_NE(line.find(Expand(c.names, t.path())), std::string::npos)
      << "expected it to name '" << Expand(c.names, t.path()) << "': " << line;
  EXPECT_NE(line.find(c.says), std::string::npos) << "expected it to say '" << c.says << "': " << line;
  EXPECT_TRUE(o.out.empty()) << "stdout: " << o.out;
  const auto after = Snapshot(t.path());
  EXPECT_TRUE(before == after) << "the outputs' folder changed: " << before.size() << " entries before, "
                               << after.size() << " after";
  if (before != after)
    for (const auto& [name, bytes] : after)
      if (!before.count(name) || before.at(name) != bytes) ADD_FAILURE() << "new or changed: " << name;
}

namespace {

// The rows of the table under "## Bad input to the CLI": case id (backquoted) -> the row.
std::map<std::string, std::string> DocumentedCases() {
  std::istringstream doc(Slurp(SourceDir() / "docs/robustness.md"));
  std::map<std::string, std::string> rows;
  std::string line;
  bool in_section = false;
  while (std::getline(doc, line)) {
    if (line.rfind("## ", 0) == 0) in_section = line == "## Bad input to the CLI";
    if (!in_section || line.rfind("| `", 0) != 0) continue;
    const size_t end = line.find('`', 3);
    if (end == std::string::npos) continue;
    const std::string id = line.substr(3, end - 3);
    EXPECT_EQ(rows.count(id), 0u) << id << " is in the table twice";
    rows[id] = line;
  }
  return rows;
}

TEST(BadInputTest, TheDocsTableListsEveryCaseAndWhatItSays) {
  std::vector<BadInputCase> cases = FrameCommandCases();
  for (auto& c : FileCommandCases()) cases.push_back(c);
  const auto rows = DocumentedCases();
  std::set<std::string> ids;
  for (const BadInputCase& c : cases) {
    EXPECT_TRUE(ids.insert(c.id).second) << c.id << " twice in the test";
    const auto row = rows.find(c.id);
    if (row == rows.end()) {
      ADD_FAILURE() << c.id << " is not in docs/robustness.md's table";
      continue;
    }
    // Its row quotes the exit code and the gist of the stderr line as the test checks them.
    EXPECT_NE(row->second.find("| 2 |"), std::string::npos) << row->second;
    EXPECT_NE(row->second.find("`" + c.says + "`"), std::string::npos)
        << "the row of " << c.id << " should quote `" << c.says << "`";
  }
  for (const auto& [id, row] : rows) EXPECT_TRUE(ids.count(id)) << id << " is in the table but not in the test";
  EXPECT_GE(cases.size(), 60u);
}

}  // namespace
}  // namespace sv::test
