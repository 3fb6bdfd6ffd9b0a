segnet:
  product: lunchbox
  num_classes: 6
  architecture: lite0
  input_px: 96
  channels: [96, 64, 48, 32, 16]
  convs_per_stage: 2
  roi_margin: 0.2
train: {batch: 16, lr: 0.0003, lr_final: 5.0e-05, lr_schedule: cosine, weight_decay: 0.0001, dice_weight: 0.5,
  fg_weight: 5.0, pool_size: 384, refresh_per_step: 2, bf16: true, full_view_prob: 0.3, look_prob: 0.8,
  seed: 0, eval_every_s: 600.0, checkpoint_every_s: 120.0, eval_frames: 32}
step: 9012
train_time_s: 5083.2
commands: [c2f_train_segmenter --product lunchbox --out runs/s20/lunchbox_lite --architecture lite0 --budget-min
    45 --seed 0 --threads 1 --eval-every-s 600, c2f_train_segmenter --resume runs/s20/lunchbox_lite.pt
    --out runs/s21/lunchbox_r --budget-min 40 --lr 3e-4 --threads 1 --eval-every-s 600]
history:
- step: 779
  train_time_s: 599.5
  eval:
    mean_surface_iou: 0.5012393971062268
    per_class: {lid: 0.5634030515894024, lid_rim: 0.3577549075312964, long_side: 0.4359307171273005, short_side: 0.33074134705332087,
      bottom: 0.8183669622298134}
    silhouette_iou: 0.7089329092739973
- step: 1585
  train_time_s: 1199.7
  eval:
    mean_surface_iou: 0.5864987460543704
    per_class: {lid: 0.6599410564497846, lid_rim: 0.4357934320497227, long_side: 0.5825523772140719, short_side: 0.46777234050794714,
      bottom: 0.7864345240503257}
    silhouette_iou: 0.7701752775212218
- step: 2476
  train_time_s: 1799.5
  eval:
    mean_surface_iou: 0.5622011652225322
    per_class: {lid: 0.6381537705119538, lid_rim: 0.43458178966440414, long_side: 0.5819972212573811,
      short_side: 0.40150826898164504, bottom: 0.7547647756972765}
    silhouette_iou: 0.7147330028183605
- step: 3354
  train_time_s: 2399.7
  eval:
    mean_surface_iou: 0.6064281034298376
    per_class: {lid: 0.7023741444059922, lid_rim: 0.48006450983430615, long_side: 0.6485462669170498,
      short_side: 0.46589419784819514, bottom: 0.7352613981436443}
    silhouette_iou: 0.7699380118818058
- step: 3804
  train_time_s: 2688.6
  eval:
    mean_surface_iou: 0.5988296634952562
    per_class: {lid: 0.6383019502412319, lid_rim: 0.4689438611105022, long_side: 0.6592736192435512, short_side: 0.47437225491008533,
      bottom: 0.7532566319709105}
    silhouette_iou: 0.7438134961654508
- step: 4924
  train_time_s: 3288.6
  eval:
    mean_surface_iou: 0.6441320943925943
    per_class: {lid: 0.8726340902641161, lid_rim: 0.495017404751527, long_side: 0.6699397004473838, short_side: 0.4804137534718897,
      bottom: 0.7026555230280549}
    silhouette_iou: 0.808282958763921
- step: 6299
  train_time_s: 3888.6
  eval:
    mean_surface_iou: 0.5945357788250073
    per_class: {lid: 0.5922496668132633, lid_rim: 0.43493978527406957, long_side: 0.5864516472270817,
      short_side: 0.5501647816642948, bottom: 0.8088730131463274}
    silhouette_iou: 0.733685410325694
- step: 7603
  train_time_s: 4488.3
  eval:
    mean_surface_iou: 0.6226468359475545
    per_class: {lid: 0.6498895086536234, lid_rim: 0.46825239837800414, long_side: 0.6554107239029975,
      short_side: 0.5278509008829734, bottom: 0.811830647920174}
    silhouette_iou: 0.7821803725842957
- step: 9012
  train_time_s: 5083.2
  eval:
    mean_surface_iou: 0.6147758394965827
    per_class: {lid: 0.6923296512110113, lid_rim: 0.4711670229677136, long_side: 0.6756846011131725, short_side: 0.553617819833367,
      bottom: 0.6810801023576492}
    silhouette_iou: 0.7414176317200483
