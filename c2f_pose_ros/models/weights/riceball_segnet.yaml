segnet:
  product: riceball
  num_classes: 6
  input_px: 96
  channels: [16, 32, 64, 96]
  convs_per_stage: 2
  roi_margin: 0.2
train: {batch: 16, lr: 0.002, lr_final: 5.0e-05, lr_schedule: cosine, weight_decay: 0.0001, dice_weight: 0.5,
  fg_weight: 5.0, pool_size: 384, refresh_per_step: 2, bf16: false, full_view_prob: 0.3, look_prob: 0.8,
  seed: 0, eval_every_s: 300.0, checkpoint_every_s: 120.0, eval_frames: 32}
step: 2032
train_time_s: 1431.2
commands: [c2f_train_segmenter --product riceball --out /work/main/runs/seg/riceball_segnet --input-px
    96 --budget-min 24 --eval-every-s 300 --threads 1]
history:
- step: 505
  train_time_s: 300.1
  eval:
    mean_surface_iou: 0.1249451851864817
    per_class: {front: 0.10088082234603998, back: 0.39662527020029753, bottom: 0.06401694584167603, left: 0.01562264832485476,
      right: 0.04758023921954026}
    silhouette_iou: 0.22469891754191457
- step: 972
  train_time_s: 600.5
  eval:
    mean_surface_iou: 0.1640813632308284
    per_class: {front: 0.1481023383554573, back: 0.34026201732034445, bottom: 0.10839652980968548, left: 0.07585437399895621,
      right: 0.1477915566696985}
    silhouette_iou: 0.2821617387898962
- step: 1427
  train_time_s: 901.1
  eval:
    mean_surface_iou: 0.10131546687712385
    per_class: {front: 0.17757039113262835, back: 0.17732921577636965, bottom: 0.039119974382094434, left: 0.02936242736556759,
      right: 0.08319532572895927}
    silhouette_iou: 0.17172271296069935
- step: 1810
  train_time_s: 1201.4
  eval:
    mean_surface_iou: 0.16750036454138123
    per_class: {front: 0.19579179956432455, back: 0.2547800510161386, bottom: 0.15287087799208762, left: 0.1060656793303284,
      right: 0.1279934148040271}
    silhouette_iou: 0.26029595740989325
- step: 2032
  train_time_s: 1431.2
  eval:
    mean_surface_iou: 0.16546493368248508
    per_class: {front: 0.23326308672698765, back: 0.2986435393144004, bottom: 0.11056173725771716, left: 0.09994313002968146,
      right: 0.08491317508363869}
    silhouette_iou: 0.2753256212197611
