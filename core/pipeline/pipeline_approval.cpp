// Pipeline's approval (pipeline.h): the operator's go for exactly the artifacts and
// trajectories of a dry run, by a hash any later change breaks.
#include "pipeline/pipeline.h"

#include <fmt/format.h>

#include "llm/fingerprint.h"
#include "pipeline/run_summary.h"

namespace nesy::pipeline {

bool Pipeline::approve(const std::string& by) {
  if (!trace_) return missing(Stage::Approve, "no successful dry-run to approve");
  if (trace_dispatched_)
    return missing(Stage::Approve,
                   "this dry run was dispatched already; its trajectories start where the arms no "
                   "longer stand (describe, plan and dry-run again)");
  const AttemptRef a = begin(Stage::Approve);
  session::Approval approval;
  approval.by = by;
  approval.at = now();
  approval.artifact_hash = approval_hash();
  approval.summary = approval_summary(*plan_, session_.program, *trace_);
  a->artifact = approval.summary;
  session_.approvals.push_back(std::move(approval));
  return finish(a);
}

bool Pipeline::dispatch_approved() const {
  return !session_.approvals.empty() && session_.approvals.back().valid && trace_ &&
         session_.approvals.back().artifact_hash == approval_hash();
}

std::string Pipeline::approval_hash() const {
  std::string text = session_.problem + "\n--\n" + session_.plan + "\n--\n" + session_.program + "\n--\n";
  if (trace_)
    for (const exec::TimedSegment& s : trace_->segments) {
      text += fmt::format("{} {:.17g}", s.arm, s.start);
      for (const robot::Joints& q : s.motion.waypoints)
        for (double v : q) text += fmt::format(" {:.17g}", v);
      text += "\n";
    }
  return llm::sha256_hex(text);
}

}  // namespace nesy::pipeline
