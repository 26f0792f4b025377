"""exurotor.analysis"""
