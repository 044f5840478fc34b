// EvaluationPage: settings -> EvaluationModel; its results -> table (directly) and the CDF chart.
#include "evaluation_page.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QSignalBlocker>
#include <QSplitter>
#include <QTableView>
#include <QVBoxLayout>

#include "component_names.h"
#include "error_cdf_chart.h"
#include "evaluation_model.h"
#include "field_statistics_model.h"
#include "project_model.h"

namespace lodestone::app {

using models::EvaluationModel;

namespace {

// A read-only table sized to its contents, so a 7 x 3 table shows every cell without scrolling.
QTableView* compactTable(QAbstractItemModel* model, QWidget* parent) {
  auto* t = new QTableView(parent);
  t->setModel(model);
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);
  t->setSelectionMode(QAbstractItemView::NoSelection);
  t->setFocusPolicy(Qt::NoFocus);
  t->setAlternatingRowColors(true);
  t->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  t->horizontalHeader()->setMinimumSectionSize(t->fontMetrics().horizontalAdvance(QStringLiteral("X', Y', Z'")) + 24);
  t->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  t->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  t->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  int h = t->horizontalHeader()->sizeHint().height() + 2 * t->frameWidth();
  for (int r = 0; r < model->rowCount(); ++r) h += t->verticalHeader()->sectionSizeHint(r);
  t->setMinimumHeight(h);
  t->setMaximumHeight(h);
  return t;
}

QGroupBox* box(const QString& title, QWidget* content, QWidget* parent) {
  auto* g = new QGroupBox(title, parent);
  auto* l = new QVBoxLayout(g);
  l->addWidget(content);
  return g;
}

}  // namespace

EvaluationPage::EvaluationPage(models::ProjectModel* project, QWidget* parent)
    : QWidget(parent),
      evaluation_(new EvaluationModel(project, this)),
      statistics_(new models::FieldStatisticsModel(project, this)) {
  setObjectName(QStringLiteral("evaluationPage"));
  results_ = compactTable(evaluation_, this);
  results_->setObjectName(QStringLiteral("evaluationTable"));
  statsTable_ = compactTable(statistics_, this);
  statsTable_->setObjectName(QStringLiteral("fieldStatisticsTable"));
  chart_ = new ErrorCdfChart(results_->model()->columnCount(), this);
  chart_->setObjectName(QStringLiteral("errorCdfChart"));
  status_ = new QLabel(this);
  status_->setWordWrap(true);

  auto* left = new QWidget(this);
  auto* leftLayout = new QVBoxLayout(left);
  leftLayout->setContentsMargins(0, 0, 0, 0);
  leftLayout->addWidget(box(tr("Localization accuracy (paper, Tables IX\u2013X)"), results_, left));
  leftLayout->addWidget(status_);
  leftLayout->addWidget(box(tr("Field variation over the site (Tables VII\u2013VIII)"), statsTable_, left));
  leftLayout->addStretch(1);

  auto* split = new QSplitter(Qt::Horizontal, this);
  split->addWidget(left);
  split->addWidget(chart_);
  split->setStretchFactor(0, 2);
  split->setStretchFactor(1, 3);
  split->setChildrenCollapsible(false);
  split->setSizes({480, 720});  // proportions; the tables need less room than the chart

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(buildControls());
  layout->addWidget(split, 1);

  connect(evaluation_, &EvaluationModel::resultsChanged, this, &EvaluationPage::showResults);
  showResults();
}

QWidget* EvaluationPage::buildControls() {
  auto* bar = new QWidget(this);
  auto* row = new QHBoxLayout(bar);
  row->setContentsMargins(0, 0, 0, 0);
  protocol_ = new QComboBox(bar);
  protocol_->addItem(tr("Leave one out"), QVariant::fromValue(EvaluationModel::Protocol::LeaveOneOut));
  protocol_->addItem(tr("Include self (paper)"), QVariant::fromValue(EvaluationModel::Protocol::IncludeSelf));
  protocol_->setToolTip(tr("Leave one out: each test fingerprint is removed from the database it is located "
                           "against.\nInclude self: it stays in, as in the paper's feasibility tests."));
  connect(protocol_, &QComboBox::currentIndexChanged, this, [this](int i) {
    evaluation_->setProtocol(protocol_->itemData(i).value<EvaluationModel::Protocol>());
  });
  roomKnown_ = new QCheckBox(tr("Room known"), bar);
  roomKnown_->setToolTip(tr("Compare only with fingerprints in the test position's room (Table X)"));
  connect(roomKnown_, &QCheckBox::toggled, evaluation_, &EvaluationModel::setRoomKnown);
  sigma_ = new QDoubleSpinBox(bar);
  sigma_->setRange(0.1, 20.0);
  sigma_->setDecimals(1);
  sigma_->setSingleStep(0.1);
  sigma_->setSuffix(QStringLiteral(" ") + models::fieldUnit());
  sigma_->setValue(evaluation_->sigma());
  sigma_->setToolTip(tr("Standard deviation of the measurement model's Gaussian kernel "
                        "(paper, Sec. III-A: 2 \u00b5T)"));
  connect(sigma_, &QDoubleSpinBox::valueChanged, evaluation_, &EvaluationModel::setSigma);

  row->addWidget(new QLabel(tr("Protocol:"), bar));
  row->addWidget(protocol_);
  row->addSpacing(12);
  row->addWidget(roomKnown_);
  row->addSpacing(12);
  row->addWidget(new QLabel(tr("\u03c3:"), bar));
  row->addWidget(sigma_);
  row->addStretch(1);
  return bar;
}

void EvaluationPage::showResults() {
  QList<QList<QPointF>> curves;
  QStringList names;
  for (int c = 0; c < evaluation_->columnCount(); ++c) {
    curves << evaluation_->cdf(c);
    names << evaluation_->columnLabel(c);
  }
  chart_->setCurves(curves, names);
  {
    const QSignalBlocker block(roomKnown_);
    roomKnown_->setEnabled(evaluation_->roomsAvailable());
    roomKnown_->setChecked(evaluation_->roomKnown() && evaluation_->roomsAvailable());
  }
  const auto* r = evaluation_->result(0);
  if (!evaluation_->errorString().isEmpty())
    status_->setText(evaluation_->errorString());
  else if (r)
    status_->setText(tr("%1 test positions; estimate: weighted mean of all fingerprint positions "
                        "(paper, equation 8).")
                         .arg(r->summary.n));
  else
    status_->clear();
}

}  // namespace lodestone::app
