// StatisticsPage: how much the field varies at each site of the project and how much of it was
// surveyed, side by side like the paper's Tables VII-VIII, with the paper's values for reference.
#pragma once

#include <QWidget>

class QTableView;

namespace lodestone::models {
class ProjectModel;
class SiteStatisticsModel;
}  // namespace lodestone::models

namespace lodestone::app {

class StatisticsPage : public QWidget {
  Q_OBJECT

 public:
  explicit StatisticsPage(models::ProjectModel* project, QWidget* parent = nullptr);
  models::SiteStatisticsModel* model() const { return model_; }
  QTableView* table() const { return table_; }

 private:
  models::SiteStatisticsModel* model_;
  QTableView* table_;
};

}  // namespace lodestone::app
