// SampleSource: state and sample-counter bookkeeping shared by every transport, and the metatype registration that
// lets RawSample cross queued (thread) connections.
#include "sample_source.h"

namespace lodestone::sensors {

SampleSource::SampleSource(QObject* parent) : QObject(parent) {
  // Idempotent; needed by name for queued connections when a source lives in another thread.
  qRegisterMetaType<lodestone::RawSample>("lodestone::RawSample");
  qRegisterMetaType<State>("lodestone::sensors::SampleSource::State");
  qRegisterMetaType<SourceStatistics>("lodestone::sensors::SourceStatistics");
  host_clock_.start();
  // Counting through our own signal gives every transport the statistics without each one
  // remembering to call a hook before it emits.
  connect(this, &SampleSource::sampleReceived, this,
          [this](const lodestone::RawSample& s) { counter_.onSample(hostSeconds(), s.t); });
}

SampleSource::~SampleSource() = default;

QString SampleSource::stateName(State s) {
  switch (s) {
    case State::Disconnected: return tr("Disconnected");
    case State::Connecting: return tr("Connecting");
    case State::Streaming: return tr("Streaming");
    case State::Error: return tr("Error");
  }
  return {};
}

SourceStatistics SampleSource::statistics() const {
  SourceStatistics s;
  counter_.fill(s, hostSeconds());
  return s;
}

bool SampleSource::sendToDevice(const QByteArray& bytes) {
  Q_UNUSED(bytes);
  return false;
}

void SampleSource::setState(State s) {
  if (s == state_) return;
  state_ = s;
  emit stateChanged(s);
}

void SampleSource::fail(const QString& message) {
  setState(State::Error);
  emit errorOccurred(message);
}

}  // namespace lodestone::sensors
