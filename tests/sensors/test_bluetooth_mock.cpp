// PrivateBus and BluezMock: see the header. dbus-daemon is forked before any Qt object exists
// (nothing else runs yet, so fork() is safe) with --nofork, so the PID we hold is the daemon's.
#include "test_bluetooth_mock.h"

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QDir>
#include <QFile>
#include <QtTest/QTest>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace lodestone::test {

namespace {

QString findDbusDaemon() {
  const QByteArray path = qgetenv("PATH");
  for (const QByteArray& dir : path.split(':')) {
    const QString exe = QString::fromLocal8Bit(dir) + QStringLiteral("/dbus-daemon");
    if (!dir.isEmpty() && ::access(exe.toLocal8Bit().constData(), X_OK) == 0) return exe;
  }
  for (const char* exe : {"/usr/bin/dbus-daemon", "/bin/dbus-daemon"})
    if (::access(exe, X_OK) == 0) return QString::fromLatin1(exe);
  return {};
}

// A system-type bus that anyone on it may use freely: it lives in our own temp dir, and only
// this test's processes know its address.
QByteArray busConfig(const QString& dir) {
  return QStringLiteral(
             "<!DOCTYPE busconfig PUBLIC \"-//freedesktop//DTD D-Bus Bus Configuration 1.0//EN\"\n"
             " \"http://www.freedesktop.org/standards/dbus/1.0/busconfig.dtd\">\n"
             "<busconfig>\n"
             "  <type>system</type>\n"
             "  <listen>unix:dir=%1</listen>\n"
             "  <auth>EXTERNAL</auth>\n"
             "  <policy context=\"default\">\n"
             "    <allow user=\"*\"/>\n"
             "    <allow own=\"*\"/>\n"
             "    <allow send_type=\"method_call\"/>\n"
             "    <allow send_type=\"signal\"/>\n"
             "    <allow send_type=\"method_return\"/>\n"
             "    <allow send_type=\"error\"/>\n"
             "    <allow receive_type=\"method_call\"/>\n"
             "    <allow receive_type=\"signal\"/>\n"
             "    <allow receive_type=\"method_return\"/>\n"
             "    <allow receive_type=\"error\"/>\n"
             "  </policy>\n"
             "</busconfig>\n")
      .arg(dir)
      .toUtf8();
}

void stopPid(pid_t pid) {
  if (pid <= 0) return;
  ::kill(pid, SIGTERM);
  for (int i = 0; i < 200; ++i) {  // up to 2 s
    if (::waitpid(pid, nullptr, WNOHANG) == pid) return;
    ::usleep(10000);
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
}

}  // namespace

PrivateBus::PrivateBus() {
  const QString exe = findDbusDaemon();
  if (exe.isEmpty()) {
    why_ = QStringLiteral("dbus-daemon is not installed (apt install dbus)");
    return;
  }
  QByteArray tmpl = qgetenv("TMPDIR");
  if (tmpl.isEmpty()) tmpl = "/tmp";
  tmpl += "/lodestone-bt-XXXXXX";
  if (!::mkdtemp(tmpl.data())) {
    why_ = QStringLiteral("cannot create a temporary directory for the private bus");
    return;
  }
  dir_ = QString::fromLocal8Bit(tmpl);
  QFile conf(dir_ + QStringLiteral("/bus.conf"));
  if (!conf.open(QIODevice::WriteOnly) || conf.write(busConfig(dir_)) < 0) {
    why_ = QStringLiteral("cannot write the private bus configuration");
    return;
  }
  conf.close();
  const QByteArray exeBytes = exe.toLocal8Bit();
  const QByteArray confArg = "--config-file=" + conf.fileName().toLocal8Bit();
  int out[2];
  if (::pipe2(out, O_CLOEXEC) != 0) {
    why_ = QStringLiteral("pipe() failed");
    return;
  }
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);  // never outlive a crashed test
    ::dup2(out[1], STDOUT_FILENO);
    ::execl(exeBytes.constData(), "dbus-daemon", confArg.constData(), "--nofork", "--print-address=1",
            "--print-pid=1", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(out[1]);
  if (pid < 0) {
    ::close(out[0]);
    why_ = QStringLiteral("fork() failed");
    return;
  }
  // Two lines: the address, then the PID.
  QByteArray text;
  const QDeadlineTimer deadline(5000);
  while (text.count('\n') < 2 && !deadline.hasExpired()) {
    pollfd p{out[0], POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(deadline.remainingTime())) <= 0) continue;
    char buf[512];
    const ssize_t n = ::read(out[0], buf, sizeof buf);
    if (n <= 0) break;
    text.append(buf, static_cast<qsizetype>(n));
  }
  ::close(out[0]);
  const QList<QByteArray> lines = text.split('\n');
  if (lines.size() < 3 || !lines[0].startsWith("unix:") || lines[1].toInt() != pid) {
    stopPid(pid);
    why_ = QStringLiteral("dbus-daemon did not start a private bus (output: %1)").arg(QString::fromLocal8Bit(text));
    return;
  }
  pid_ = pid;
  address_ = QString::fromLocal8Bit(lines[0]);
  ::setenv("DBUS_SYSTEM_BUS_ADDRESS", lines[0].constData(), 1);
  ::setenv("BLUETOOTH_FORCE_DBUS_LE_VERSION", "5.66", 1);
}

PrivateBus::~PrivateBus() {
  stopPid(pid_);
  if (!dir_.isEmpty()) QDir(dir_).removeRecursively();
}

bool BluezMock::dbusmockInstalled(QString* why) {
  QProcess probe;
  probe.start(QStringLiteral("/usr/bin/python3"), {QStringLiteral("-c"), QStringLiteral("import dbusmock, gi")});
  if (!probe.waitForFinished(10000) || probe.exitStatus() != QProcess::NormalExit || probe.exitCode() != 0) {
    *why = QStringLiteral("python3-dbusmock is not installed for /usr/bin/python3 (apt install python3-dbusmock)");
    return false;
  }
  return true;
}

bool BluezMock::start(const QString& peerScript, QString* why) {
  const auto dieWithUs = [] { ::prctl(PR_SET_PDEATHSIG, SIGTERM); };
  mock_ = std::make_unique<QProcess>();
  mock_->setChildProcessModifier(dieWithUs);
  mock_->setProcessChannelMode(QProcess::MergedChannels);
  mock_->setStandardOutputFile(bus_.dir() + QStringLiteral("/dbusmock.log"));
  mock_->start(QStringLiteral("/usr/bin/python3"), {QStringLiteral("-m"), QStringLiteral("dbusmock"),
                                                    QStringLiteral("--system"), QStringLiteral("--template"),
                                                    QStringLiteral("bluez5")});
  if (!mock_->waitForStarted(5000)) {
    *why = QStringLiteral("cannot run python3 -m dbusmock: %1").arg(mock_->errorString());
    return false;
  }
  peer_ = std::make_unique<QProcess>();
  peer_->setChildProcessModifier(dieWithUs);
  peer_->setStandardErrorFile(bus_.dir() + QStringLiteral("/peer.err"));
  peer_->start(QStringLiteral("/usr/bin/python3"),
               {peerScript, QString::number(QCoreApplication::applicationPid())});
  if (!peer_->waitForStarted(5000)) {
    *why = QStringLiteral("cannot run %1: %2").arg(peerScript, peer_->errorString());
    return false;
  }
  const QString first = command({}, 15000);
  if (first != QLatin1String("ready")) {
    *why = QStringLiteral("the BlueZ mock did not come up: '%1'\n%2").arg(first, log());
    return false;
  }
  return true;
}

void BluezMock::stopProcess(QProcess* p) {
  if (!p || p->state() == QProcess::NotRunning) return;
  p->terminate();  // SIGTERM to its PID
  if (!p->waitForFinished(3000)) {
    p->kill();
    p->waitForFinished(1000);
  }
}

void BluezMock::stop() {
  if (peer_ && peer_->state() == QProcess::Running) {
    peer_->write("quit\n");
    if (!peer_->waitForFinished(2000)) stopProcess(peer_.get());
  }
  stopProcess(mock_.get());
  peer_.reset();
  mock_.reset();
}

bool BluezMock::readLines() {
  if (!peer_) return false;
  partial_ += peer_->readAllStandardOutput();
  bool any = false;
  qsizetype nl;
  while ((nl = partial_.indexOf('\n')) >= 0) {
    const QString line = QString::fromUtf8(partial_.left(nl)).trimmed();
    partial_.remove(0, nl + 1);
    any = true;
    if (line.startsWith(QLatin1String("event "))) {
      events_ << line.mid(6);
      seen_ << line.mid(6);
    } else {
      replies_ << line;
    }
  }
  return any;
}

QString BluezMock::command(const QString& line, int timeoutMs) {
  if (!peer_) return QStringLiteral("error no peer");
  if (!line.isEmpty()) peer_->write((line + QLatin1Char('\n')).toUtf8());
  const QDeadlineTimer deadline(timeoutMs);
  readLines();
  while (replies_.isEmpty() && !deadline.hasExpired() && peer_->state() == QProcess::Running) {
    QTest::qWait(5);
    readLines();
  }
  if (replies_.isEmpty()) return QStringLiteral("error no answer to '%1' within %2 ms").arg(line).arg(timeoutMs);
  return replies_.takeFirst();
}

QString BluezMock::takeEvent(const QString& prefix, int timeoutMs) {
  const QDeadlineTimer deadline(timeoutMs);
  for (;;) {
    readLines();
    for (qsizetype i = 0; i < events_.size(); ++i)
      if (events_[i].startsWith(prefix)) return events_.takeAt(i);
    if (deadline.hasExpired()) return {};
    QTest::qWait(5);
  }
}

QString BluezMock::log() const {
  QFile f(bus_.dir() + QStringLiteral("/dbusmock.log"));
  QFile e(bus_.dir() + QStringLiteral("/peer.err"));
  QString text;
  if (f.open(QIODevice::ReadOnly)) text += QString::fromUtf8(f.readAll().right(4000));
  if (e.open(QIODevice::ReadOnly)) text += QStringLiteral("\n--- peer stderr ---\n") + QString::fromUtf8(e.readAll().right(4000));
  return text;
}

}  // namespace lodestone::test
