#!/bin/sh
# One part of a split render: part $JOB_COMPLETION_INDEX (0 … PARTS−1) of $PARTS, the frames
# floor(I·T/N) … floor((I+1)·T/N) − 1 of the scene's T frames (`inbetween render --part I/N`), so
# the parts never overlap and leave no gap. Kubernetes sets JOB_COMPLETION_INDEX in an Indexed Job
# (deploy/render-job.yaml); anything else that runs N copies can set it too (docs/render-farm.md).
#   SCENE        the scene file
#   OUT_DIR      folder for the parts (shared by all of them), named part-0000.mp4, part-0001.mp4, …
#   PARTS        how many parts: the Job's `completions`
#   FORMAT       mp4 (default) or webm; RENDER_ARGS: more render options, e.g. "--size 1920x1080"
#   INBETWEEN    the command (default: npx --no-install inbetween)
set -eu
: "${JOB_COMPLETION_INDEX:?the part number, 0 … PARTS-1 (Kubernetes sets it in an Indexed Job)}"
: "${PARTS:?how many parts (the Job completions)}"
: "${SCENE:?the scene file}"
: "${OUT_DIR:?the folder for the parts}"
part=$(printf '%04d' "$JOB_COMPLETION_INDEX")
# RENDER_ARGS and INBETWEEN are split into words on purpose.
# shellcheck disable=SC2086
exec ${INBETWEEN:-npx --no-install inbetween} render "$SCENE" -o "$OUT_DIR/part-$part.${FORMAT:-mp4}" \
  --part "$JOB_COMPLETION_INDEX/$PARTS" --quiet ${RENDER_ARGS:-}
