// `record --source URI -o LOG [--seconds N]`: streams any source into a Lodestone raw log (see
// core/io/raw_log.h) until the time is up, the source ends, or Ctrl-C; every sample written is
// flushed as it arrives, so an interrupted or crashed recording keeps what it got.
#include <cstdio>
#include <memory>
#include <string>

#include "cli_source_run.h"
#include "raw_log_recorder.h"
#include "verbs.h"

namespace lodestone::cli {

namespace {

int run(const Args& args) {
  SourceRunOptions o;
  o.uri = args.get_or("source", "");
  if (o.uri.empty()) throw UsageError("--source URI is required (serial:/dev/ttyUSB0, replay:FILE, sim:demo, ...)");
  const std::string out = args.get_or("output", "");
  if (out.empty()) throw UsageError("-o LOG is required");
  o.seconds = args.number("seconds", 0.0);
  if (o.seconds < 0) throw UsageError("--seconds must not be negative");
  o.timeout_s = args.number("timeout", 10.0);
  if (!(o.timeout_s > 0)) throw UsageError("--timeout must be positive");
  o.progress = !args.flag("quiet");

  std::unique_ptr<sensors::RawLogRecorder> recorder;
  std::string write_error;
  const auto setup = [&](sensors::SampleSource& source, std::string& error) {
    recorder = std::make_unique<sensors::RawLogRecorder>(&source, QString::fromStdString(out),
                                                         QString::fromStdString(o.uri));
    QObject::connect(recorder.get(), &sensors::RawLogRecorder::errorOccurred,
                     [&](const QString& m) { write_error = m.toStdString(); });
    QString e;
    if (!recorder->start(&e)) {
      error = e.toStdString();
      return false;
    }
    return true;
  };
  const SourceRunResult r = run_source(o, setup, nullptr);
  recorder->stop();
  if (!write_error.empty()) throw std::runtime_error(write_error + " (" + std::to_string(recorder->written()) +
                                                     " samples are in " + out + ")");
  std::printf("Recorded %llu samples from %s to %s in %.1f s%s; parse errors: %s\n",
              static_cast<unsigned long long>(recorder->written()), r.source_id.c_str(), out.c_str(), r.elapsed_s,
              r.interrupted ? " (interrupted)" : r.source_ended ? " (end of the recording)" : "",
              parse_error_summary(r.stats).c_str());
  return 0;
}

Verb record_verb() {
  VerbSpec s;
  s.name = "record";
  s.synopsis = "--source URI -o LOG [--seconds N]";
  s.summary = "Record a sensor (serial, replay, simulator) to a raw log that replays identically.";
  s.options = {
      {"source", "URI", "serial:/dev/ttyUSB0?baud=115200&protocol=motioncal, replay:FILE[?speed=N], sim:demo[?rate=..]"},
      {"output", "LOG", "the raw log to write (overwritten)"},
      {"seconds", "N", "stop after N seconds (default: until Ctrl-C or the end of a replay)"},
      {"timeout", "S", "fail when no sample arrives within S seconds (default 10)"},
      {"quiet", "", "no progress line"},
  };
  return {s, run, 40};
}

const bool registered = register_verb(record_verb());

}  // namespace

}  // namespace lodestone::cli
