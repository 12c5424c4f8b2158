"""Rule derive_masks: head, mouth, eye and background masks on the reference frame (figure 5-1)."""

import json
from pathlib import Path

from speechmorph.atomic import write_json
from speechmorph.masks import stage
from speechmorph.media import iter_frames
from speechmorph.report.masks_figure import plot_masks
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
cfg = sm.params.masks
ref = stage.read_reference(sm.input.reference)
dirs = {Path(d).name: Path(d) for d in sm.input.utterances}
reference = next(f for i, f in enumerate(iter_frames(dirs[ref["id"]] / "frames.mkv")) if i == ref["frame"])
aligned = {Path(d).name: Path(d) for d in sm.input.aligned}
usable = [(d / "frames.mkv", aligned[uid] / "frame_phones.tsv") for uid, d in dirs.items()
          if json.loads((aligned[uid] / "record.json").read_text())["status"] == "ok"]
if cfg["source"] == "files":
    masks = {k: stage.load_image_mask(cfg["files"][k], reference.shape[:2]) for k in stage.NAMES}
else:
    masks = stage.derive(reference, usable, cfg["utterances"])
stage.save(sm.output.masks, masks, reference, cfg["feather_px"])
metrics = {"source": cfg["source"], "area_px": {k: int(v.sum()) for k, v in masks.items()}}
if sm.params.truth_dir:
    metrics["iou_with_truth"] = stage.truth_iou(masks, Path(sm.params.truth_dir), ref["id"], ref["frame"])
write_json(sm.output.metrics, metrics)
plot_masks(sm.output.masks, sm.output.figure, f"{sm.params.corpus_name}: masks on {ref['id']} frame {ref['frame']}")
log.info("masks: %s", metrics)
