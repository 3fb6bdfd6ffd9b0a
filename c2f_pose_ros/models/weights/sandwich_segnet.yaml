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
  seed: 0, eval_every_s: 600.0, checkpoint_every_s: 120.0, eval_frames: 32}
step: 3772
train_time_s: 2687.7
commands: [c2f_train_segmenter --product sandwich --out runs/s20/sandwich_lite --architecture lite0 --budget-min
    45 --seed 0 --threads 1 --eval-every-s 600]
history:
- step: 771
  train_time_s: 599.9
  eval:
    mean_surface_iou: 0.263508459811741
    per_class: {front: 0.3158409110223506, back: 0.1937066571296053, bottom: 0.14646962150007217, left: 0.27547019020725666,
      right: 0.523654882279135, flap: 0.12590849673202614}
    silhouette_iou: 0.3088789146964392
- step: 1556
  train_time_s: 1199.4
  eval:
    mean_surface_iou: 0.3217825546038339
    per_class: {front: 0.31968922206225486, back: 0.28204627055825804, bottom: 0.3132566072240078, left: 0.3544757384691003,
      right: 0.5022852569137437, flap: 0.15894223239563882}
    silhouette_iou: 0.42741586073500965
- step: 2425
  train_time_s: 1798.9
  eval:
    mean_surface_iou: 0.44530072923536324
    per_class: {front: 0.49776746122940013, back: 0.43295009246925237, bottom: 0.456084062233919, left: 0.4129859532552311,
      right: 0.6360527276953216, flap: 0.2359640785290551}
    silhouette_iou: 0.5868481447579629
- step: 3298
  train_time_s: 2398.8
  eval:
    mean_surface_iou: 0.4666533678960414
    per_class: {front: 0.5444871996230564, back: 0.39788653226410853, bottom: 0.5073549435681527, left: 0.5111851653653118,
      right: 0.5969936309749022, flap: 0.2420127355807168}
    silhouette_iou: 0.6318778771134852
- step: 3772
  train_time_s: 2687.7
  eval:
    mean_surface_iou: 0.5368666809425612
    per_class: {front: 0.5627685446337692, back: 0.49244409270290795, bottom: 0.5397296538446111, left: 0.5845099801039728,
      right: 0.685998889351659, flap: 0.3557489250184464}
    silhouette_iou: 0.6670100115234197
