segnet:
  product: lunchbox
  num_classes: 6
  input_px: 96
  channels: [16, 32, 64, 96]
  convs_per_stage: 2
  roi_margin: 0.2
train: {batch: 16, lr: 0.002, lr_final: 5.0e-05, lr_schedule: cosine, weight_decay: 0.0001, dice_weight: 0.5,
  fg_weight: 5.0, pool_size: 384, refresh_per_step: 2, bf16: false, full_view_prob: 0.3, look_prob: 0.8,
  seed: 0, eval_every_s: 300.0, checkpoint_every_s: 120.0, eval_frames: 32}
step: 2286
train_time_s: 1431.7
commands: [c2f_train_segmenter --product lunchbox --out /work/main/runs/seg/lunchbox_segnet --input-px
    96 --budget-min 24 --eval-every-s 300 --threads 1]
history:
- step: 484
  train_time_s: 300.2
  eval:
    mean_surface_iou: 0.31984668823620693
    per_class: {lid: 0.513073836889286, lid_rim: 0.23951372815677865, long_side: 0.3382210885716448, short_side: 0.027372699943585346,
      bottom: 0.4810520876197403}
    silhouette_iou: 0.5869106816894316
- step: 963
  train_time_s: 600.1
  eval:
    mean_surface_iou: 0.4000110988262013
    per_class: {lid: 0.5425008864424552, lid_rim: 0.2572817001792618, long_side: 0.42908019979529627,
      short_side: 0.06107326681595948, bottom: 0.7101194408980339}
    silhouette_iou: 0.6965720604496867
- step: 1430
  train_time_s: 900.3
  eval:
    mean_surface_iou: 0.4464429021049091
    per_class: {lid: 0.6184986287334443, lid_rim: 0.32460866347221357, long_side: 0.4982246326144717,
      short_side: 0.1554400655524251, bottom: 0.635442520151991}
    silhouette_iou: 0.6811416932150416
- step: 1914
  train_time_s: 1200.8
  eval:
    mean_surface_iou: 0.47976632799659163
    per_class: {lid: 0.6872319549639943, lid_rim: 0.34973002130407066, long_side: 0.5788415443434163,
      short_side: 0.16140029183507446, bottom: 0.6216278275364023}
    silhouette_iou: 0.7025412401678568
- step: 2286
  train_time_s: 1431.7
  eval:
    mean_surface_iou: 0.4582511221391896
    per_class: {lid: 0.5937110523249346, lid_rim: 0.37805930872364546, long_side: 0.5516703293845333,
      short_side: 0.15599376819420394, bottom: 0.6118211520686309}
    silhouette_iou: 0.6793042379856401
