/*
 * settings_access.cpp - the keywords of the demcontact LIGGGHTS model: one
 * per law parameter of the core's table that LIGGGHTS names ("law tsuji",
 * "stiffness 2e4"), kept as the deck's text for the core to read
 * (dc_values_set_text).
 *
 * LIGGGHTS 3.8's Settings class parses the model keywords of pair_style gran
 * and fix wall/gran, but offers only on/off, yes/no and double settings in
 * its public interface (a double setting cannot tell "not given" from its
 * default); its Setting base class is public, the map holding the settings
 * is private. C++ exempts names in an explicit template instantiation from
 * access checking ([temp.explicit]), which gives a pointer to that member
 * without modifying or re-declaring the LIGGGHTS class. The setting
 * inserted is a Setting subclass, deleted by ~Settings like every other
 * setting; parsing and "Unknown argument or wrong keyword order" stay
 * LIGGGHTS's.
 *
 * Licence: GPL-2.0-or-later, as LIGGGHTS, whose headers this file includes
 * (the liggghts-plugin/ package; the core it calls is MIT OR Apache-2.0).
 */
#include "normal_model_demcontact.h"

namespace demcontact_liggghts {
namespace {

typedef std::map<std::string, Setting *> SettingMap;

struct SettingsMapTag {
  typedef SettingMap Settings::*type;
  friend type member_pointer(SettingsMapTag);
};

template <typename Tag, typename Tag::type Member>
struct ExposeMember {
  friend typename Tag::type member_pointer(Tag) { return Member; }
};

template struct ExposeMember<SettingsMapTag, &Settings::settings>;

/* A keyword with one value, kept as the deck's word: the core's table
   reads it (a choice's name or a number, by the parameter's row), so the
   keyword has no type or default of its own here and "not given" stays
   "not given". */
class TextSetting : public Setting {
 public:
  explicit TextSetting(const std::string &name) : Setting(name, 1) {}
  void registerTarget(std::string &text, bool &given) {
    targets_.push_back(std::make_pair(&text, &given));
    text.clear();
    given = false;
  }
  int parseArguments(char **args) {
    if (name != args[0]) return 0;  // not this keyword
    if (!args[1]) {
      error_message = "keyword '" + name + "' needs a value";
      return -1;
    }
    for (size_t k = 0; k < targets_.size(); ++k) {
      *targets_[k].first = args[1];
      *targets_[k].second = true;
    }
    return 2;
  }
  void print_value(FILE *out) {
    if (targets_.empty() || !*targets_[0].second)
      fprintf(out, "(not given)");
    else
      fprintf(out, "%s", targets_[0].first->c_str());
  }

 private:
  std::vector<std::pair<std::string *, bool *> > targets_;
};

}  // namespace

void register_text_setting(Settings &settings, const char *name, std::string &text, bool &given) {
  SettingMap &map = settings.*member_pointer(SettingsMapTag());
  const std::string key(name);
  TextSetting *setting = NULL;
  SettingMap::iterator it = map.find(key);
  if (it == map.end()) {
    setting = new TextSetting(key);
    map[key] = setting;
  } else {
    setting = dynamic_cast<TextSetting *>(it->second);
  }
  if (setting) setting->registerTarget(text, given);
}

}  // namespace demcontact_liggghts
