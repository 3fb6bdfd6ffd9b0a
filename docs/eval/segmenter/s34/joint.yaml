segnet:
  product: sandwich+riceball
  num_classes: 12
  architecture: lite0
  input_px: 96
  channels: [96, 64, 48, 32, 16]
  convs_per_stage: 2
  roi_margin: 0.2
train: {batch: 16, lr: 0.001, lr_final: 5.0e-05, lr_schedule: cosine, weight_decay: 0.0001, dice_weight: 0.5,
  fg_weight: 5.0, pool_size: 384, refresh_per_step: 2, bf16: true, full_view_prob: 0.3, look_prob: 0.8,
  shapes_prob: 0.5, gamma_prob: 0.5, face_shade_prob: 0.0, seed: 0, eval_every_s: 1000000000.0, checkpoint_every_s: 120.0,
  eval_frames: 32, ema_decay: 0.0}
channels:
  sandwich: [0, 1, 2, 3, 4, 5, 6]
  riceball: [0, 7, 8, 9, 10, 11]
step: 3315
train_time_s: 2398.6
commands: [docs/eval/segmenter/s34/joint.py train --budget-min 40 --out runs/s34seg/joint]
history:
- step: 3315
  train_time_s: 2398.6
  eval: {}
