// Checks that a database is as the engine made it, before anything is
// written into it (and, in `merge`, before an input is read): a database
// from elsewhere is input. Its schema version alone does not say that its
// pages are sound or that no trigger rewrites what the engine writes.
#pragma once

#include <string>

#include "engine/store/sqlite.h"

namespace jumpsweep::store {

// PRAGMA quick_check (the b-tree structure of every table and index, in
// time linear in the file; not the content of indexes against their
// tables). Throws DbError (exit 4: corruption) with its first finding.
void CheckIntegrity(const Database& db);

// Refuses (DbInputError, exit 2: nothing written) a database holding a
// trigger or a view that the migrations up to its schema version
// (`version`) do not create, or one of theirs with another definition: a
// trigger could rewrite results as they are written, a view what readers
// see. Version 0 (a new file) must hold none.
void CheckOwnTriggersAndViews(const Database& db, int version);

}  // namespace jumpsweep::store
