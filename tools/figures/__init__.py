"""Every matplotlib figure (Agg backend); the analyses return data and the commands ask for figures here."""
