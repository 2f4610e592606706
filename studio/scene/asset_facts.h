// An asset's facts for the Properties panel and the log, in the studio's language: the labels,
// numbers (QLocale: "113.662" in German), sizes and units translated, and the engine's up-axis
// reason and warnings (messages, mrc/util/message.h) through app/engine_text.h.
// inspect::toText gives the same facts for the CLI.
#pragma once

#include "mrc/inspect/asset_info.h"

#include <QCoreApplication>
#include <QString>

namespace mrc::studio {

class AssetFacts {
    Q_DECLARE_TR_FUNCTIONS(AssetFacts)

  public:
    // Thread-safe: the loader describes files on its worker thread.
    static QString text(const inspect::AssetInfo& info);
};

}  // namespace mrc::studio
