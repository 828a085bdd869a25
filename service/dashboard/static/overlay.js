// The words of a run's overlay link (overlay_viewer_url), by the kind of job that made the
// run: what the viewer will lay over what. One table for the run list's link and the
// hindcast panel's; a hindcast is a simulation job driven by a record's inputs.
export const OVERLAY_LINK_TEXT = {
  simulation: "open with its record (measured against simulated)",
  calibration: "open with its measurement (measured against the best fit)",
  estimate: "open the estimate (estimate against measured bit speed)",
};

export function overlayLinkText(jobKind) {
  return OVERLAY_LINK_TEXT[jobKind] ?? "open with its measurement";
}
