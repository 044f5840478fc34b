// FingerprintTableModel: the current site's fingerprints as a table (position, room, sample count,
// the mean field components and the spread of F), for lists, sorting and export previews.
#pragma once

#include <QAbstractTableModel>

namespace lodestone::models {

class ProjectModel;

class FingerprintTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { X, Y, Room, Samples, F, Xs, Ys, Zs, Hs, StdF, ColumnCount };
  Q_ENUM(Column)
  // Qt::DisplayRole is formatted text; RawValueRole is the number itself (double, NaN when the
  // value is unknown; the room name for Room) so a proxy can sort numerically.
  enum Role { RawValueRole = Qt::UserRole + 1, PositionRole };  // PositionRole: QPointF site metres

  explicit FingerprintTableModel(ProjectModel* project, QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

 private:
  ProjectModel* project_;
};

}  // namespace lodestone::models
