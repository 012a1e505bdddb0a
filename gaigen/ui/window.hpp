// gaigen-ui's window (FLTK 1.3): the spec's text beside its basis, metric,
// types and functions, the Generate button, and the profile read back. The
// logic is SpecDocument's (spec_document.hpp); the public members are what
// the X tests press.
#pragma once
#include <FL/Fl_Box.H>
#include <FL/Fl_Button.H>
#include <FL/Fl_Check_Button.H>
#include <FL/Fl_Double_Window.H>
#include <FL/Fl_Hold_Browser.H>
#include <FL/Fl_Input.H>
#include <FL/Fl_Menu_Bar.H>
#include <FL/Fl_Text_Buffer.H>
#include <FL/Fl_Text_Display.H>
#include <FL/Fl_Text_Editor.H>

#include <optional>
#include <string>
#include <vector>

#include "spec_document.hpp"

namespace gaigen::ui {

class GaigenWindow : public Fl_Double_Window {
 public:
  GaigenWindow(int w, int h);
  ~GaigenWindow() override;

  // File > Open / New; false (and the message in the log) when the file cannot be read.
  bool open(const std::string& path);
  void new_spec();
  const SpecDocument& document() const { return doc_; }
  // The text's line highlighted as the error's (0: none), read from the editor's style buffer.
  int highlighted_line() const;
  std::string log_text() const;
  std::string editor_text() const;
  void set_editor_text(const std::string& text);  // as if typed: the lists follow

  // The buttons and fields, for the callbacks (and the tests).
  Fl_Input *out_dir_, *profile_path_, *type_name_, *type_blades_, *function_words_, *metric_a_, *metric_b_,
      *metric_value_;
  Fl_Button *generate_, *load_profile_, *apply_profile_, *add_type_, *remove_type_, *add_function_, *remove_function_,
      *set_metric_;
  Fl_Check_Button* remove_unused_;
  Fl_Hold_Browser *types_, *functions_;
  Fl_Browser *metric_, *report_;
  Fl_Box *basis_, *error_;

  // The actions behind the buttons.
  void generate();
  void load_profile();
  void apply_loaded_profile();
  void add_type();
  void remove_selected_type();
  void add_function();
  void remove_selected_function();
  void set_metric_entry();
  void text_changed();
  void save();                            // File > Save: the text to the document's file
  void save_as(const std::string& path);  // File > Save as

 private:
  void show_document(bool replace_text);
  void log(const std::string& text);
  SpecDocument doc_;
  std::optional<ProfileReport> report_data_;
  std::vector<int> type_lines_, function_lines_;
  Fl_Menu_Bar* menu_;
  Fl_Text_Buffer *text_, *style_, *log_buffer_;
  Fl_Text_Editor* editor_;
  Fl_Text_Display* log_;
  bool updating_ = false;
  std::string basis_label_, error_label_;
};

}  // namespace gaigen::ui
