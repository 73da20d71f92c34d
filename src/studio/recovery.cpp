#include "studio/recovery.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>

#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>

#include "studio/qt_types.hpp"
#include "toile/error.hpp"
#include "toile/file_io.hpp"

namespace fs = std::filesystem;

namespace toile::studio {
namespace {

constexpr int kRecoveryVersion = 1;

bool process_running(long long pid) {
  // Signal 0 checks that the process exists without touching it; EPERM
  // means it exists under another user.
  return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
}

}  // namespace

RecoveryStore::RecoveryStore(fs::path dir, long long pid) : dir_(std::move(dir)), pid_(pid) {}

void RecoveryStore::write(const MappingDocument& doc, const fs::path& original) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw OutputError(dir_.string() + ": cannot create the recovery folder: " + ec.message());
  const std::string stem = "recovery-" + std::to_string(pid_);
  save_mapping_document(doc, dir_ / (stem + ".xml"));
  QJsonObject info{
      {"version", kRecoveryVersion},
      {"pid", static_cast<qint64>(pid_)},
      {"document", to_qstring(original)},
      {"saved", QDateTime::currentDateTimeUtc().toString(Qt::ISODate)},
  };
  // The info file last: a recovery counts only once both are complete.
  write_file_atomically(dir_ / (stem + ".json"), QJsonDocument(info).toJson().toStdString());
}

void RecoveryStore::clear() {
  std::error_code ec;
  const std::string stem = "recovery-" + std::to_string(pid_);
  fs::remove(dir_ / (stem + ".json"), ec);
  fs::remove(dir_ / (stem + ".xml"), ec);
}

std::vector<RecoveredDocument> RecoveryStore::left_by_crashes() const {
  std::vector<RecoveredDocument> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir_, ec)) {
    const fs::path info_path = e.path();
    if (info_path.extension() != ".json" || info_path.stem().string().rfind("recovery-", 0) != 0) {
      continue;
    }
    try {
      const std::string text = read_file(info_path.string());
      const QJsonObject info = QJsonDocument::fromJson(QByteArray::fromStdString(text)).object();
      if (info.value("version").toInt() != kRecoveryVersion) continue;
      const long long pid = info.value("pid").toInteger();
      if (pid == pid_ || process_running(pid)) continue;
      fs::path xml = info_path;
      xml.replace_extension(".xml");
      RecoveredDocument r{
          load_mapping_document(xml), info.value("document").toString().toStdString(),
          QDateTime::fromString(info.value("saved").toString(), Qt::ISODate), xml, info_path};
      out.push_back(std::move(r));
    } catch (const std::exception&) {
      continue;  // a damaged recovery file is not worth a message at start
    }
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.saved > b.saved; });
  return out;
}

void RecoveryStore::discard(const RecoveredDocument& recovered) {
  std::error_code ec;
  fs::remove(recovered.info, ec);
  fs::remove(recovered.xml, ec);
}

fs::path default_recovery_dir() {
  if (const char* env = std::getenv("TOILE_STUDIO_RECOVERY"); env && *env) return env;
  return fs::path(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation).toStdString()) /
         "recovery";
}

}  // namespace toile::studio
