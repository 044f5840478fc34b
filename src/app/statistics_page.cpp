// StatisticsPage: a read-only table over SiteStatisticsModel and a note on reading it.
#include "statistics_page.h"

#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QTableView>
#include <QVBoxLayout>

#include "site_statistics_model.h"

namespace lodestone::app {

StatisticsPage::StatisticsPage(models::ProjectModel* project, QWidget* parent)
    : QWidget(parent), model_(new models::SiteStatisticsModel(project, this)) {
  setObjectName(QStringLiteral("statisticsPage"));
  table_ = new QTableView(this);
  table_->setObjectName(QStringLiteral("siteStatisticsTable"));
  table_->setModel(model_);
  table_->setSelectionMode(QAbstractItemView::NoSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setMinimumSectionSize(90);
  table_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->setAlternatingRowColors(true);

  auto* box = new QGroupBox(tr("Field variation and coverage per site (paper, Tables VII\u2013VIII)"), this);
  auto* boxLayout = new QVBoxLayout(box);
  boxLayout->addWidget(table_);

  auto* note = new QLabel(
      tr("\u03c3 is the standard deviation of a component over all fingerprints of the site: the larger it is, "
         "the more the field changes from cell to cell and the easier cells are to tell apart. The paper "
         "measured \u03c3 X\u2032/Y\u2032/Z\u2032 of 5.70/4.63/5.11 \u00b5T in a house, 5.49/5.52/4.65 in an "
         "apartment and 6.99/4.84/8.08 in a lab (Table VII), against 1.45/1.28/0.55 in a garden and "
         "3.53/3.30/2.65 in a street (Table VIII)."),
      this);
  note->setWordWrap(true);
  note->setObjectName(QStringLiteral("statisticsNote"));

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(box, 1);
  layout->addWidget(note);
}

}  // namespace lodestone::app
