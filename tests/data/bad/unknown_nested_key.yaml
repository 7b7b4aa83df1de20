airframe:
  preset: luukkonen2011
  mas_kg: 0.5
