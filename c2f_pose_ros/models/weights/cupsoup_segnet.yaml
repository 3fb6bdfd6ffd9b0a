segnet:
  product: cupsoup
  num_classes: 7
  input_px: 128
  channels: [16, 32, 64, 96]
  convs_per_stage: 2
  roi_margin: 0.2
train: {batch: 16, lr: 0.002, lr_final: 5.0e-05, lr_schedule: cosine, weight_decay: 0.0001, dice_weight: 0.5,
  fg_weight: 5.0, pool_size: 384, refresh_per_step: 2, bf16: true, full_view_prob: 0.3, look_prob: 0.8,
  seed: 0, eval_every_s: 300.0, checkpoint_every_s: 120.0, eval_frames: 32}
step: 2078
train_time_s: 2378.6
commands: [c2f_train_segmenter --product cupsoup --out /work/main/runs/cupsoup_segnet --budget-min 40
    --threads 1]
history:
- step: 239
  train_time_s: 300.3
  eval:
    mean_surface_iou: 0.07830356279978697
    per_class: {lid: 0.16516162349263064, bottom: 0.07619642200322851, label: 0.11460122228511671, side: 0.06541393369969864,
      back_panel: 0.03281484790642895, lid_mark: 0.015633327411618405}
    silhouette_iou: 0.18098214840838595
- step: 455
  train_time_s: 600.4
  eval:
    mean_surface_iou: 0.16831378731512572
    per_class: {lid: 0.1765765467322034, bottom: 0.2885656767427706, label: 0.23291871397067357, side: 0.14772938163462251,
      back_panel: 0.0907860067586801, lid_mark: 0.07330639805180429}
    silhouette_iou: 0.2801757508520165
- step: 641
  train_time_s: 901.9
  eval:
    mean_surface_iou: 0.18543419067519784
    per_class: {lid: 0.17880031951849307, bottom: 0.22352961407340216, label: 0.28076913074008897, side: 0.13571671143218794,
      back_panel: 0.1879791947601618, lid_mark: 0.10581017352685317}
    silhouette_iou: 0.32012056644965786
- step: 911
  train_time_s: 1202.3
  eval:
    mean_surface_iou: 0.2664185958403236
    per_class: {lid: 0.169944295470505, bottom: 0.4287859411147673, label: 0.37648013812475034, side: 0.2971612022216678,
      back_panel: 0.20045954209016317, lid_mark: 0.12568045602008834}
    silhouette_iou: 0.362095229667461
- step: 1226
  train_time_s: 1503.2
  eval:
    mean_surface_iou: 0.3085005823337104
    per_class: {lid: 0.24089967678162363, bottom: 0.4039513022867455, label: 0.493771322237155, side: 0.18216530912543816,
      back_panel: 0.2087722067067857, lid_mark: 0.3214436768645143}
    silhouette_iou: 0.3854155017724357
- step: 1524
  train_time_s: 1803.2
  eval:
    mean_surface_iou: 0.2973510701446747
    per_class: {lid: 0.2743797827943089, bottom: 0.45080792144827936, label: 0.3263406413456494, side: 0.20021014876320342,
      back_panel: 0.24093451940815763, lid_mark: 0.2914334071084494}
    silhouette_iou: 0.39028708186258976
- step: 1818
  train_time_s: 2104.1
  eval:
    mean_surface_iou: 0.35109025939832045
    per_class: {lid: 0.33736061388076966, bottom: 0.4227361697743896, label: 0.3745290937127911, side: 0.2614659483411802,
      back_panel: 0.35437932636206054, lid_mark: 0.3560704043187314}
    silhouette_iou: 0.4577137502032073
- step: 2078
  train_time_s: 2378.6
  eval:
    mean_surface_iou: 0.31454163523556616
    per_class: {lid: 0.30850157274082984, bottom: 0.4057119969586705, label: 0.3630323327916102, side: 0.22145711276127134,
      back_panel: 0.2966595041791695, lid_mark: 0.2918872919818457}
    silhouette_iou: 0.4038548718254425
