/* libfcg: four-finger force-closure grasps of polyhedral objects.
 *
 * Ownership: every handle you create with an fcg_..._create or _load function
 * you destroy with its _destroy function; anything the library returns by
 * pointer (strings, arrays) belongs to the handle it came from and stays valid
 * until that handle is destroyed.
 *
 * Thread safety: every function may be called from any thread. An fcg_object
 * is immutable once created, so any number of threads may read one at once;
 * destroy it only when no other thread still uses it. Error text is kept per
 * thread (fcg_last_error) and per object and thread (fcg_object_last_error),
 * so threads never see each other's messages. The library sets no locale and
 * its results do not depend on the caller's locale. No C++ exception crosses
 * this interface.
 */
#ifndef FCG_FCG_H
#define FCG_FCG_H

#include "fcg/export.h"
#include "fcg/status.h"
#include "fcg/version.h"
#include "fcg/object.h"
#include "fcg/score.h"
#include "fcg/grasp.h"

#endif /* FCG_FCG_H */
