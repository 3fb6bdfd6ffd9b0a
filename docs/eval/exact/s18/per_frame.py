import csv, sys
d = sys.argv[1]; p = sys.argv[2]
a=list(csv.DictReader(open(f'{d}/{p}_gt_ours.csv')))
b=list(csv.DictReader(open(f'{d}/{p}_gt_ours_exact.csv')))
print("frame rot L/E   tz L/E   conf L/E   time L/E  loss L/E")
for x,y in zip(a,b):
    print(x['frame'], *(f"{float(x[k]):7.2f}/{float(y[k]):7.2f}" for k in ('rot_deg','tz_mm','confidence','time_s','loss')))
