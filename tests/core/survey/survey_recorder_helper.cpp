// Test helper for test_survey_crash_safety: records a long survey into a project file the way the
// Survey page does (one ProjectFile::add_fingerprint per completed cell, 200-sample captures with
// raw samples) and prints "committed N" after each commit, so the test can SIGKILL it mid-survey.
// Usage: survey_recorder_helper FILE CELLS SAMPLES_PER_CELL
//        survey_recorder_helper --open FILE   (another process opening a project: prints the
//        error and exits 3 when it is refused as in use, 0 when it opened)
#include <cstdio>
#include <cstdlib>
#include <string>

#include "io/project_file.h"

using namespace lodestone;

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--open") {
    try {
      ProjectFile::open(argv[2]).load();
      return 0;
    } catch (const ProjectInUseError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return 3;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return 1;
    }
  }
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s FILE CELLS SAMPLES_PER_CELL\n", argv[0]);
    return 2;
  }
  const int cells = std::atoi(argv[2]);
  const int per_cell = std::atoi(argv[3]);
  try {
    ProjectFile file = ProjectFile::create(argv[1]);
    Site site;
    site.name = "Long corridor";
    site.rooms = {{"Corridor", {{0, 0}, {static_cast<double>(cells), 0}, {static_cast<double>(cells), 1}, {0, 1}}}};
    file.add_site(site);
    std::printf("ready\n");
    std::fflush(stdout);
    for (int k = 0; k < cells; ++k) {
      Fingerprint fp;
      fp.position = {k + 0.5, 0.5};
      fp.sensor_id = "helper";
      fp.timestamp = 1.7e9 + k;
      fp.note = "cell " + std::to_string(k);
      // Sample values encode the cell, so a test can tell a complete capture from a mix.
      for (int i = 0; i < per_cell; ++i) {
        RawSample s;
        s.t = k * 100.0 + i * 0.01;
        s.mag = Vec3(static_cast<double>(k), static_cast<double>(i), 40.0);
        fp.samples.push_back(s);
      }
      summarize_samples(fp);
      file.add_fingerprint(site.name, fp);
      std::printf("committed %d\n", k + 1);
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
