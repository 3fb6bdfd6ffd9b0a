segnet:
  product: riceball
  num_classes: 6
  architecture: lite0
  input_px: 96
  channels: [96, 64, 48, 32, 16]
  convs_per_stage: 2
  roi_margin: 0.2
train: {batch: 16, lr: 0.001, lr_final: 5.0e-05, lr_schedule: cosine, weight_decay: 0.0001, dice_weight: 0.5,
  fg_weight: 5.0, pool_size: 384, refresh_per_step: 2, bf16: true, full_view_prob: 0.3, look_prob: 0.8,
  shapes_prob: 0.5, gamma_prob: 0.5, face_shade_prob: 0.0, seed: 0, eval_every_s: 100000.0, checkpoint_every_s: 120.0,
  eval_frames: 32, ema_decay: 0.0}
step: 2244
train_time_s: 1199.1
commands: [c2f_train_segmenter --product riceball --out runs/s34seg/sep_riceball --budget-min 20 --seed
    0 --threads 1 --eval-every-s 100000 --ema-decay 0]
history:
- step: 2244
  train_time_s: 1199.1
  eval:
    mean_surface_iou: 0.6460805496067819
    per_class: {front: 0.6582653654895332, back: 0.8518733068679399, bottom: 0.5587316019776098, left: 0.589170751541711,
      right: 0.5723617221571151}
    silhouette_iou: 0.7723530915373458
