segnet:
  product: cupsoup
  num_classes: 5
  input_px: 96
  channels: [16, 32, 64, 96]
  convs_per_stage: 2
  roi_margin: 0.2
train: {batch: 16, lr: 0.002, lr_final: 5.0e-05, lr_schedule: cosine, weight_decay: 0.0001, dice_weight: 0.5,
  fg_weight: 5.0, pool_size: 384, refresh_per_step: 2, bf16: false, full_view_prob: 0.3, look_prob: 0.8,
  seed: 0, eval_every_s: 300.0, checkpoint_every_s: 120.0, eval_frames: 32}
step: 1406
train_time_s: 1427.7
commands: [c2f_train_segmenter --product cupsoup --out /work/main/runs/seg/cupsoup_segnet --input-px 96
    --budget-min 24 --eval-every-s 300 --threads 1]
history:
- step: 375
  train_time_s: 300.4
  eval:
    mean_surface_iou: 0.25860961507874786
    per_class: {lid: 0.335425584458347, bottom: 0.3298413262094236, label: 0.19542576878482235, side: 0.1737457808623985}
    silhouette_iou: 0.42653604950205565
- step: 667
  train_time_s: 600.6
  eval:
    mean_surface_iou: 0.3467635508061031
    per_class: {lid: 0.3752173068633442, bottom: 0.5922722208467442, label: 0.2566439710081265, side: 0.16292070450619767}
    silhouette_iou: 0.4000632536825588
- step: 943
  train_time_s: 901.1
  eval:
    mean_surface_iou: 0.3406726324312482
    per_class: {lid: 0.3338398291420805, bottom: 0.516699158329734, label: 0.2700709484690067, side: 0.24208059378417154}
    silhouette_iou: 0.448464117302461
- step: 1195
  train_time_s: 1201.3
  eval:
    mean_surface_iou: 0.3544307117677893
    per_class: {lid: 0.42313853398695334, bottom: 0.49733785388183743, label: 0.2742981431506022, side: 0.22294831605176432}
    silhouette_iou: 0.443213724047382
- step: 1406
  train_time_s: 1427.7
  eval:
    mean_surface_iou: 0.3735237901784475
    per_class: {lid: 0.4195723600131982, bottom: 0.5275298378047536, label: 0.28889043769166434, side: 0.25810252520417404}
    silhouette_iou: 0.4883377129778757
