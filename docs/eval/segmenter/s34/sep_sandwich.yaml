segnet:
  product: sandwich
  num_classes: 7
  architecture: lite0
  input_px: 96
  channels: [96, 64, 48, 32, 16]
  convs_per_stage: 2
  roi_margin: 0.2
train: {batch: 16, lr: 0.001, lr_final: 5.0e-05, lr_schedule: cosine, weight_decay: 0.0001, dice_weight: 0.5,
  fg_weight: 5.0, pool_size: 384, refresh_per_step: 2, bf16: true, full_view_prob: 0.3, look_prob: 0.8,
  shapes_prob: 0.5, gamma_prob: 0.5, face_shade_prob: 0.0, seed: 0, eval_every_s: 100000.0, checkpoint_every_s: 120.0,
  eval_frames: 32, ema_decay: 0.0}
step: 2109
train_time_s: 1199.0
commands: [c2f_train_segmenter --product sandwich --out runs/s34seg/sep_sandwich --budget-min 20 --seed
    0 --threads 1 --eval-every-s 100000 --ema-decay 0]
history:
- step: 2109
  train_time_s: 1199.0
  eval:
    mean_surface_iou: 0.5526315373152685
    per_class: {front: 0.5795257574707066, back: 0.5291164658634538, bottom: 0.5922726769363478, left: 0.5711485407289095,
      right: 0.6224043450851074, flap: 0.4213214378070856}
    silhouette_iou: 0.6927246585693496
