/* libfcg: four-finger force-closure grasps of polyhedral objects.
 *
 * Ownership: every handle you create with an fcg_..._create or _load function
 * you destroy with its _destroy function. Strings the library returns belong
 * to it: fcg_status_string() and fcg_version_string() are static;
 * fcg_object_warning() and fcg_plan_result_reason() stay valid until their
 * handle is destroyed. Error text is shorter-lived: fcg_last_error() stays
 * valid until the next call that fails on the same thread, and
 * fcg_object_last_error() / fcg_plan_result_last_error() until the next call
 * on that handle that fails on the same thread, or until the handle is
 * destroyed (and none outlives its thread). Copy a message to keep it.
 * A plan result holds copies of all it reports: it stays valid after the
 * object it was planned on is destroyed.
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
