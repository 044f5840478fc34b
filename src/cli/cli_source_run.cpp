// run_source: the event loop of the live verbs. Ctrl-C is caught with a flag polled by a timer, so
// the loop ends normally and whatever was recorded is flushed and closed.
#include "cli_source_run.h"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>

#include "cli_args.h"
#include "heatmap_png.h"
#include "replay_source.h"
#include "source_uri.h"

namespace lodestone::cli {

namespace {

std::atomic<bool> g_interrupted{false};
extern "C" void on_sigint(int) { g_interrupted = true; }

// One application object for the whole CLI (main() destroys it before static destruction).
void ensure_application() { ensure_gui_application(); }

}  // namespace

std::string parse_error_summary(const sensors::SourceStatistics& stats) {
  std::string out;
  for (std::size_t r = 0; r < kRejectReasonCount; ++r) {
    if (stats.parse.rejected[r] == 0) continue;
    if (!out.empty()) out += ", ";
    out += std::string(reject_reason_name(static_cast<RejectReason>(r))) + " " + std::to_string(stats.parse.rejected[r]);
  }
  return out.empty() ? "none" : out;
}

SourceRunResult run_source(const SourceRunOptions& o,
                           const std::function<bool(sensors::SampleSource&, std::string& error)>& setup,
                           const std::function<void(const RawSample&)>& on_sample) {
  ensure_application();
  QString error;
  const auto uri = sensors::parseSourceUri(QString::fromStdString(o.uri), &error);
  if (!uri) throw UsageError("--source: " + error.toStdString());
  std::unique_ptr<sensors::SampleSource> source = sensors::makeSource(*uri, &error);
  if (!source) throw std::runtime_error(error.toStdString());
  if (auto* replay = qobject_cast<sensors::ReplaySource*>(source.get()); replay && !replay->loadNotes().isEmpty())
    std::fprintf(stderr, "%s: %s\n", o.uri.c_str(), replay->loadNotes().toStdString().c_str());
  std::string setup_error;
  if (setup && !setup(*source, setup_error)) throw std::runtime_error(setup_error);

  SourceRunResult r;
  r.source_id = source->id().toStdString();
  QEventLoop loop;
  std::string failure;
  QElapsedTimer clock;
  const auto finish = [&] { loop.quit(); };

  QObject::connect(source.get(), &sensors::SampleSource::sampleReceived, &loop, [&](const RawSample& s) {
    if (o.samples > 0 && r.samples >= o.samples) return;  // the rest of a burst after the last one
    ++r.samples;
    if (on_sample) on_sample(s);
    if (o.samples > 0 && r.samples >= o.samples) finish();
  });
  QObject::connect(source.get(), &sensors::SampleSource::errorOccurred, &loop, [&](const QString& m) {
    if (source->state() == sensors::SampleSource::State::Error) failure = m.toStdString();  // thrown below
    else std::fprintf(stderr, "%s: %s\n", o.uri.c_str(), m.toStdString().c_str());
  });
  QObject::connect(source.get(), &sensors::SampleSource::stateChanged, &loop, [&](sensors::SampleSource::State s) {
    if (s == sensors::SampleSource::State::Error) {
      failure = "the source failed";  // replaced by the message that follows the state change
      QMetaObject::invokeMethod(&loop, &QEventLoop::quit, Qt::QueuedConnection);
    } else if (s == sensors::SampleSource::State::Disconnected && qobject_cast<sensors::ReplaySource*>(source.get())) {
      r.source_ended = true;  // a replay that reached its end (a serial source reconnects instead)
      finish();
    }
  });

  QTimer tick;
  tick.setInterval(100);
  double last_report = 0.0;
  QObject::connect(&tick, &QTimer::timeout, &loop, [&] {
    const double t = static_cast<double>(clock.elapsed()) / 1000.0;
    if (g_interrupted) {
      r.interrupted = true;
      finish();
    } else if (o.seconds > 0 && t >= o.seconds) {
      finish();
    } else if (r.samples == 0 && t >= o.timeout_s) {
      failure = "no samples from " + o.uri + " within " + std::to_string(static_cast<int>(o.timeout_s)) +
                " s (is the device sending? check the path, baud rate and protocol)";
      const auto st = source->statistics();
      if (st.bytes > 0)
        failure += "; " + std::to_string(st.bytes) + " bytes arrived, parse errors: " + parse_error_summary(st);
      finish();
    } else if (o.progress && t - last_report >= 1.0) {
      last_report = t;
      const auto st = source->statistics();
      std::fprintf(stderr, "\r%llu samples, %.1f Hz, parse errors %llu   ", static_cast<unsigned long long>(r.samples),
                   st.rate_hz, static_cast<unsigned long long>(st.parse_errors()));
      std::fflush(stderr);
    }
  });

  g_interrupted = false;
  const auto previous = std::signal(SIGINT, on_sigint);
  clock.start();
  tick.start();
  // Started from the loop so that signals emitted by start() itself are seen.
  QTimer::singleShot(0, source.get(), [&] { source->start(); });
  loop.exec();
  std::signal(SIGINT, previous);
  if (o.progress && last_report > 0) std::fprintf(stderr, "\n");
  r.elapsed_s = static_cast<double>(clock.elapsed()) / 1000.0;
  r.stats = source->statistics();
  source->stop();
  if (!failure.empty()) throw std::runtime_error(failure);
  return r;
}

}  // namespace lodestone::cli
