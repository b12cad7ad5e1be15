# Variant of Sec. 5.4 that shows Fig. 9 (docs/reproduction.md, "Figs. 8 and 9").
# One change from configs/paper-2d-double-stiffness.yaml: PB-IC's inner loop has no
# acceleration feed-forward (tau = J^T F + h + H [D (qdot_d - qdot) + P (q_d - q)]), as an
# industrial position servo behaves. With the feed-forward of Eq. 5 PB-IC keeps contact.
base: paper-2d-double-stiffness.yaml
pb:
  acceleration_feedforward: false
